// Compiled only to build the test executables' shared precompiled header (tests/CMakeLists.txt).
