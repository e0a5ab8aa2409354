# Geometry input and fitting (Algorithm 1: Read_Device_Geometry, Fit_Device_Geometry; Section 4.2).
# toml++ (Debian libtomlplusplus-dev) is header-only and used by the readers of this stage alone.
file(GLOB metree_geometry_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_library(geometry SOURCES ${metree_geometry_sources} USES element)
