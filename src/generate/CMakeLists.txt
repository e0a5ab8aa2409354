# Random valid devices for fuzzing other mesh generators, and their TOML, .poly and .geo text
# (docs/generate.md). Uses the geometry stage alone; only the command line uses it.
file(GLOB metree_generate_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_library(generate SOURCES ${metree_generate_sources} USES geometry)
