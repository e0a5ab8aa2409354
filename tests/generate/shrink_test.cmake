# metree shrink (docs/generate.md, "Shrinking"): a generated 6-region device, and a command that fails
# (grep finds r2, `!` turns that into exit 1) exactly while region r2 is in the candidate: the result is
# r2 alone. examples/mosfet.toml, its doping profiles in the substrate and the gate oxide, and a command
# that fails while the drain's doping window is in the file: one region (the substrate) and one entry
# (the profile, now of the substrate alone) are left, written whole. A command that passes on the device itself is refused with exit 3 and nothing is written.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${METREE} generate --seed 3 --regions 6 -o ${WORK}/d.toml RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "metree generate: exit ${status}")
endif()
execute_process(COMMAND ${METREE} shrink ${WORK}/d.toml --quiet --until "! grep -q 'name = \"r2\"' {}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT out MATCHES "shrink: 6 regions -> 1, ")
  message(FATAL_ERROR "metree shrink: exit ${status}\n${out}${err}")
endif()
file(READ ${WORK}/d.shrunk.toml shrunk)
string(REGEX MATCHALL "\\[\\[region\\]\\]" regions "${shrunk}")
list(LENGTH regions count)
if(NOT count EQUAL 1 OR NOT shrunk MATCHES "name = \"r2\"")
  message(FATAL_ERROR "the shrunk device is not r2 alone:\n${shrunk}")
endif()
file(READ ${EXAMPLES}/mosfet.toml mosfet)
string(REPLACE "regions = [\"substrate\"]" "regions = [\"substrate\", \"gate_oxide\"]" mosfet "${mosfet}")
file(WRITE ${WORK}/mosfet-two-region-profiles.toml "${mosfet}")
execute_process(COMMAND ${METREE} shrink ${WORK}/mosfet-two-region-profiles.toml --quiet -o ${WORK}/mosfet.toml
                        --until "! grep -q 'window = { min = \\[1.3' {}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT out MATCHES "shrink: 5 regions -> 1, 8 entries -> 1, 40 vertices -> 8, 0 coordinates rounded \\(10 runs of the command\\)")
  message(FATAL_ERROR "metree shrink mosfet.toml: exit ${status}\n${out}${err}")
endif()
file(READ ${WORK}/mosfet.toml shrunk)
if(NOT shrunk MATCHES "name = \"substrate\"" OR NOT shrunk MATCHES "\nregions = \\[\"substrate\"\\]\n" OR NOT shrunk MATCHES "\\[\\[doping\\]\\]\nname = \"drain\"\ntype = \"donor\"\nprofile = \"gaussian\"\nconcentration = 1e20\n"
   OR shrunk MATCHES "contact|interface|gate_oxide")
  message(FATAL_ERROR "the shrunk mosfet is not the substrate with the drain's profile:\n${shrunk}")
endif()
execute_process(COMMAND ${METREE} fit ${WORK}/mosfet.toml RESULT_VARIABLE status OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "metree fit on the shrunk mosfet: exit ${status}\n${err}")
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
