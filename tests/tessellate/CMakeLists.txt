file(GLOB metree_tessellate_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_tests(tessellate ${metree_tessellate_test_sources})
target_include_directories(metree_tessellate_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../forest)
