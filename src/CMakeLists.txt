# One library per pipeline stage, in pipeline order (docs/index.md):
#
#   kernel -> element -> geometry -> generate -> forest -> balance -> tessellate -> voronoi -> io -> check -> solve
#   -> pipeline -> cli (and the Python module, python/: another client of the pipeline)
#
# Each stage links only the stages it uses, all of them before it; the checkers and the solver use only
# the kernel. The rule is enforced by the include path: every stage's public headers
# (include/metree/<stage>.hpp and include/metree/<stage>/) are linked into an include root of the stage's
# own in the build tree, and a target sees only the roots of the stages it links. An include against the
# pipeline's direction (metree/check.hpp from src/forest) then fails to build: no such file.
set(METREE_STAGE_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/stage-include)

find_package(CLI11 REQUIRED)                         # the command line
find_package(nlohmann_json REQUIRED)                 # summary.json, every --json
find_package(OpenSSL REQUIRED COMPONENTS Crypto)     # the SHA-256 of the input in summary.json

# The exact kernel pulls in CGAL and GMP, most of each file's compile time: one precompiled header,
# built once and reused by every stage library (metree_stage_library).
add_library(metree_library_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/kernel/pch.cpp)

# metree_stage_library(STAGE SOURCES ... [USES stage ...]): the library metree_STAGE (alias
# metree::STAGE) of src/STAGE, with the public headers of the stage and of the stages it uses.
function(metree_stage_library stage)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;USES")
  set(root ${METREE_STAGE_INCLUDE_ROOT}/${stage})
  file(MAKE_DIRECTORY ${root}/metree)
  foreach(header IN ITEMS ${stage}.hpp ${stage})
    if(EXISTS ${PROJECT_SOURCE_DIR}/include/metree/${header})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/metree/${header} ${root}/metree/${header} SYMBOLIC)
    endif()
  endforeach()
  add_library(metree_${stage} ${arg_SOURCES})
  add_library(metree::${stage} ALIAS metree_${stage})
  target_include_directories(metree_${stage} PUBLIC $<BUILD_INTERFACE:${root}>)
  foreach(used IN LISTS arg_USES)
    target_link_libraries(metree_${stage} PUBLIC metree_${used})
  endforeach()
  target_link_libraries(metree_${stage} PRIVATE metree_warnings)
  if(METREE_PRECOMPILED_HEADERS)
    target_precompile_headers(metree_${stage} REUSE_FROM metree_library_pch)
  endif()
  set_property(GLOBAL APPEND PROPERTY METREE_LIBRARY_TARGETS metree_${stage})
endfunction()

foreach(stage kernel element geometry generate forest balance tessellate voronoi io check solve pipeline)
  add_subdirectory(${stage})
endforeach()

# The kernel's usage requirements, not the kernel itself: every stage library reuses this header, the
# kernel's included.
target_link_libraries(metree_library_pch PRIVATE CGAL::CGAL PkgConfig::GMPXX metree_warnings)
target_include_directories(metree_library_pch PRIVATE ${METREE_STAGE_INCLUDE_ROOT}/kernel)
target_compile_definitions(metree_library_pch PRIVATE CGAL_USE_GMPXX=1)
if(METREE_PRECOMPILED_HEADERS)
  target_precompile_headers(metree_library_pch PRIVATE <metree/kernel.hpp> <algorithm> <map> <string> <vector>)
endif()
set_property(GLOBAL APPEND PROPERTY METREE_LIBRARY_TARGETS metree_library_pch)

# Everything at once, for the tests, the fuzz harnesses, the proofs and the benchmarks.
add_library(metree INTERFACE)
add_library(metree::metree ALIAS metree)
target_link_libraries(metree INTERFACE metree_pipeline metree_generate)

file(GLOB metree_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(metree_cli ${metree_cli_sources})
set_target_properties(metree_cli PROPERTIES OUTPUT_NAME metree RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(metree_cli PRIVATE metree_pipeline metree_generate metree_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
