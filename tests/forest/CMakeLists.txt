file(GLOB metree_forest_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_tests(forest ${metree_forest_test_sources})
