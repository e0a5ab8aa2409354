file(GLOB metree_tessellate_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_tests(tessellate ${metree_tessellate_test_sources})
