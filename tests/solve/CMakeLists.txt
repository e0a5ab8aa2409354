file(GLOB metree_solve_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_tests(solve ${metree_solve_test_sources})
target_include_directories(metree_solve_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../forest)
