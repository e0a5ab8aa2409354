file(GLOB metree_voronoi_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_tests(voronoi ${metree_voronoi_test_sources})
# examples_test.cpp meshes every examples/*.toml of the source tree.
target_compile_definitions(metree_voronoi_tests PRIVATE METREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
