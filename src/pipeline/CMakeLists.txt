# The pipeline (docs/pipeline.md): Algorithm 1 from a device file to a checked mesh, its box data and
# its files, as one library call; the command line and the tests call it.
file(GLOB metree_pipeline_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_library(pipeline SOURCES ${metree_pipeline_sources} USES geometry forest balance tessellate voronoi io check solve)
target_link_libraries(metree_pipeline PRIVATE nlohmann_json::nlohmann_json OpenSSL::Crypto)
configure_file(${PROJECT_SOURCE_DIR}/include/metree/version.hpp.in
               ${METREE_STAGE_INCLUDE_ROOT}/pipeline/metree/version.hpp @ONLY)
