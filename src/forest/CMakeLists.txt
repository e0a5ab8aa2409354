# The forest and Refine_Grid (docs/forest.md, docs/refinement.md; Sections 4.1, 4.3).
file(GLOB metree_forest_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_library(forest SOURCES ${metree_forest_sources} USES geometry)
# The doping criterion evaluates exp, erfc and asinh with certified rounding (forest/doping.hpp).
find_path(MPFR_INCLUDE_DIR mpfr.h REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
target_include_directories(metree_forest SYSTEM PRIVATE ${MPFR_INCLUDE_DIR})
target_link_libraries(metree_forest PRIVATE ${MPFR_LIBRARY})
# The doping in doubles names its interval arithmetic as doping.cpp names MPFR's.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/doping_in_doubles.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
