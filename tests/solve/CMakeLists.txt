file(GLOB metree_solve_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_tests(solve ${metree_solve_test_sources})
