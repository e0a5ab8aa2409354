// Compiled only to build the stage libraries' shared precompiled header (src/CMakeLists.txt).
