# Runs TETGEN -pqAa0.001 on POLY in DIR, then METREE check --json on its mesh three ways: --threads 1,
# --threads 2 and --reference. The reports must be identical (the mesh is not admissible: status 1 each).
include(${CMAKE_CURRENT_LIST_DIR}/tetgen_run.cmake)
metree_run_tetgen(-pqAa0.001 -Q)
# Each report in a variable of its own: a JSON text may hold semicolons, which a CMake list would split.
foreach(run IN ITEMS "one_thread|--threads|1" "two_threads|--threads|2" "reference|--reference")
  string(REPLACE "|" ";" fields "${run}")
  list(POP_FRONT fields name)
  execute_process(COMMAND ${METREE} check ${stem}.1.ele --json ${fields} WORKING_DIRECTORY ${DIR}
                  RESULT_VARIABLE status OUTPUT_VARIABLE ${name} ERROR_VARIABLE err)
  if(NOT status EQUAL 1)
    message(FATAL_ERROR "metree check ${fields} exited ${status}, expected 1 (not admissible):\n${err}")
  endif()
endforeach()
if(NOT one_thread STREQUAL two_threads)
  message(FATAL_ERROR "the reports with 1 and 2 threads differ:\n${one_thread}\n---\n${two_threads}")
endif()
if(NOT one_thread STREQUAL reference)
  message(FATAL_ERROR "the fast and the reference reports differ:\n${one_thread}\n---\n${reference}")
endif()
string(JSON violations GET "${one_thread}" violations)
message(STATUS "identical reports, ${violations} violations")
