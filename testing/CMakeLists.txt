# The test-support library (docs/testing.md): the oracles, the one builder of small forests, the meshes
# and the generators that the tests and the fuzz harnesses share. Headers under include/metree/testing;
# the RapidCheck generators (generators.hpp, forest_generators.hpp, pipeline_cases.hpp,
# leaf_generators.hpp, check_generators.hpp) are header-only, so that the fuzz harnesses, which do
# not link RapidCheck, use the rest.
add_library(metree_testing STATIC src/forest_shapes.cpp src/meshed_forest.cpp src/split_oracles.cpp)
target_include_directories(metree_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(metree_testing PUBLIC metree::metree PRIVATE metree_warnings)
if(METREE_PRECOMPILED_HEADERS)
  target_precompile_headers(metree_testing REUSE_FROM metree_library_pch)
endif()
set_property(GLOBAL APPEND PROPERTY METREE_LIBRARY_TARGETS metree_testing)
