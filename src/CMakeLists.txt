# One library, one folder per pipeline stage, each adding its sources with target_sources.
# Dependencies run one way along the pipeline: kernel -> element -> geometry -> forest -> balance -> ...
add_library(metree)
add_library(metree::metree ALIAS metree)
target_include_directories(metree PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)
target_link_libraries(metree PUBLIC CGAL::CGAL PkgConfig::GMPXX PRIVATE metree_warnings)
target_compile_definitions(metree PUBLIC CGAL_USE_GMPXX=1)

configure_file(${PROJECT_SOURCE_DIR}/include/metree/version.hpp.in
               ${PROJECT_BINARY_DIR}/include/metree/version.hpp @ONLY)

# The stages, in pipeline order; a stage folder exists once its work has started.
foreach(stage kernel element geometry forest balance tessellate voronoi io check solve)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()

file(GLOB metree_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(metree_cli ${metree_cli_sources})
set_target_properties(metree_cli PROPERTIES OUTPUT_NAME metree RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)  # metree check --json, summary.json
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # the SHA-256 of the input in summary.json
target_link_libraries(metree_cli PRIVATE metree::metree metree_warnings CLI11::CLI11 nlohmann_json::nlohmann_json OpenSSL::Crypto)

# The exact kernel pulls in CGAL and GMP, most of each file's compile time: precompile it once.
if(METREE_PRECOMPILED_HEADERS)
  target_precompile_headers(metree PRIVATE <metree/kernel.hpp> <algorithm> <map> <string> <vector>)
endif()
