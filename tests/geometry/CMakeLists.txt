file(GLOB metree_geometry_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_tests(geometry ${metree_geometry_tests})
