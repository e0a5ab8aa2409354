# The pipeline as a library (docs/pipeline.md). The test executable links metree_pipeline alone - no
# test-support library - as a user's program would, and compares what it makes in process with the
# files `metree mesh` writes (the fixtures below).
add_executable(metree_pipeline_tests pipeline_test.cpp)
target_link_libraries(metree_pipeline_tests PRIVATE metree_pipeline metree_warnings GTest::gtest_main)
if(METREE_PRECOMPILED_HEADERS)
  target_precompile_headers(metree_pipeline_tests REUSE_FROM metree_library_pch)
endif()

set(cli_mesh ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${cli_mesh})
foreach(case IN ITEMS "pyramid|pyramid.toml" "trench_tets|trench.toml|--tets-only")
  string(REPLACE "|" ";" fields "${case}")
  list(POP_FRONT fields name)
  list(POP_FRONT fields device)
  add_test(NAME pipeline.cli_mesh.${name}
           COMMAND metree_cli mesh ${PROJECT_SOURCE_DIR}/examples/${device} ${fields} -o ${cli_mesh}/${name} --quiet)
  set_tests_properties(pipeline.cli_mesh.${name} PROPERTIES LABELS pipeline FIXTURES_SETUP pipeline_cli_mesh)
endforeach()

target_compile_definitions(metree_pipeline_tests PRIVATE METREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                         METREE_CLI_MESH_DIR="${cli_mesh}")
gtest_discover_tests(metree_pipeline_tests
  TEST_PREFIX "pipeline."
  PROPERTIES LABELS pipeline FIXTURES_REQUIRED pipeline_cli_mesh
  DISCOVERY_TIMEOUT 60)

# docs/pipeline.md's example, compiled from the page itself and run on a bundled device.
file(READ ${PROJECT_SOURCE_DIR}/docs/pipeline.md page)
string(REGEX MATCH "<!-- example: pipeline_example.cpp -->\n```cpp\n(.*)\n```\n<!-- end of example -->" found "${page}")
if(NOT found)
  message(FATAL_ERROR "docs/pipeline.md has no example between '<!-- example: pipeline_example.cpp -->' and '<!-- end of example -->'")
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/pipeline_example.cpp CONTENT "${CMAKE_MATCH_1}\n" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/pipeline.md)
add_executable(metree_pipeline_example ${CMAKE_CURRENT_BINARY_DIR}/pipeline_example.cpp)
target_link_libraries(metree_pipeline_example PRIVATE metree_pipeline metree_warnings)
add_test(NAME pipeline.docs_example COMMAND metree_pipeline_example ${PROJECT_SOURCE_DIR}/examples/pyramid.toml
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(pipeline.docs_example PROPERTIES LABELS pipeline
  PASS_REGULAR_EXPRESSION "pyramid: [1-9][0-9]* points, [1-9][0-9]* cells, admissible, box volumes sum to 13/6")

# bench/table1 (a benchmark) on much coarser devices, so that the script keeps working.
find_program(METREE_TABLE1_PYTHON NAMES python3 REQUIRED)
add_test(NAME pipeline.table1.coarse
         COMMAND ${METREE_TABLE1_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/table1_coarse.py $<TARGET_FILE:metree_cli>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/table1-coarse.md)
set_tests_properties(pipeline.table1.coarse PROPERTIES LABELS pipeline TIMEOUT 600)

# scripts/figures.py (docs/figures/) regenerates one small figure; Debian's python3 has meshio and matplotlib.
find_program(METREE_FIGURES_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME pipeline.figures.mosfet
         COMMAND ${METREE_FIGURES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/figures_test.py $<TARGET_FILE:metree_cli>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/figures)
set_tests_properties(pipeline.figures.mosfet PROPERTIES LABELS pipeline TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "figures: .*mosfet.png, 1000 x 800, [0-9]+ bytes")
add_test(NAME pipeline.figures.algorithm3
         COMMAND ${METREE_FIGURES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/figures_test.py $<TARGET_FILE:metree_cli>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/figures algorithm3 1000 1000)
set_tests_properties(pipeline.figures.algorithm3 PROPERTIES LABELS pipeline TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "figures: .*algorithm3.png, 1000 x 1000, [0-9]+ bytes")
