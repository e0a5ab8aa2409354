file(GLOB metree_voronoi_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_tests(voronoi ${metree_voronoi_test_sources})
