# metree shrink (docs/generate.md, "Shrinking"): a generated 6-region device, and a command that fails
# (grep finds r2, `!` turns that into exit 1) exactly while region r2 is in the candidate: the result is
# r2 alone. A command that passes on the device itself is refused with exit 3 and nothing is written.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${METREE} generate --seed 3 --regions 6 -o ${WORK}/d.toml RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "metree generate: exit ${status}")
endif()
execute_process(COMMAND ${METREE} shrink ${WORK}/d.toml --quiet --until "! grep -q 'name = \"r2\"' {}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT out MATCHES "shrink: 6 regions -> 1 ")
  message(FATAL_ERROR "metree shrink: exit ${status}\n${out}${err}")
endif()
file(READ ${WORK}/d.shrunk.toml shrunk)
string(REGEX MATCHALL "\\[\\[region\\]\\]" regions "${shrunk}")
list(LENGTH regions count)
if(NOT count EQUAL 1 OR NOT shrunk MATCHES "name = \"r2\"")
  message(FATAL_ERROR "the shrunk device is not r2 alone:\n${shrunk}")
endif()
execute_process(COMMAND ${METREE} shrink ${WORK}/d.toml --quiet -o ${WORK}/none.toml --until "true"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 3 OR NOT err MATCHES "does not fail on the device itself" OR EXISTS ${WORK}/none.toml)
  message(FATAL_ERROR "a command that passes: exit ${status}\n${out}${err}")
endif()
file(GLOB leftovers ${WORK}/.shrink-*)
if(leftovers)
  message(FATAL_ERROR "candidates left behind: ${leftovers}")
endif()
