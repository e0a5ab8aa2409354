# Geometry input and fitting (Algorithm 1: Read_Device_Geometry, Fit_Device_Geometry; Section 4.2).
file(GLOB metree_geometry_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(metree PRIVATE ${metree_geometry_sources})
