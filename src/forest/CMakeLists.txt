file(GLOB metree_forest_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(metree PRIVATE ${metree_forest_sources})
