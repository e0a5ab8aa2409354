file(GLOB metree_voronoi_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_tests(voronoi ${metree_voronoi_test_sources})
target_include_directories(metree_voronoi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../forest)
