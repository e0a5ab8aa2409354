# Runs one proof program (PROGRAM) and keeps its output in OUTPUT for proof.claims_documented, then
# prints the output so that ctest's FAIL_REGULAR_EXPRESSION sees the `refuted ` lines; fails on a
# non-zero exit status.
execute_process(COMMAND ${PROGRAM} ${ARGS} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE status)
file(WRITE ${OUTPUT} "${out}")
execute_process(COMMAND ${CMAKE_COMMAND} -E echo_append "${out}${err}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} exited with status ${status}")
endif()
