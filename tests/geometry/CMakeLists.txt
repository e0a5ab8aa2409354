file(GLOB metree_geometry_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_tests(geometry ${metree_geometry_tests})
# It includes the readers' patched toml++ (src/geometry/toml.hpp), which must not meet the unpatched one.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/toml_patch_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
