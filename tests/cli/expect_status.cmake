# Runs COMMAND with ARGS (separated by |) and fails unless it exits with EXPECT_STATUS and its output
# (stdout and stderr) matches the regular expression EXPECT_OUTPUT.
string(REPLACE "|" ";" arguments "${ARGS}")
execute_process(COMMAND ${COMMAND} ${arguments} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL EXPECT_STATUS)
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECT_STATUS}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "output does not match '${EXPECT_OUTPUT}'\nstdout:\n${out}\nstderr:\n${err}")
endif()
