# The command line, run as a user runs it: every bundled example fits (exit 0, counts printed), every
# file of the bad-input catalogue is refused with exit status 3 and its expected error code, and usage
# errors exit 2.
file(GLOB metree_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.toml)
foreach(example IN LISTS metree_examples)
  get_filename_component(stem ${example} NAME_WE)
  add_test(NAME cli.fit.${stem} COMMAND metree_cli fit ${example})
  set_tests_properties(cli.fit.${stem} PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "The number of macro-elements is [1-9][0-9]*: ")
endforeach()

file(GLOB metree_bad_inputs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/bad/*.toml)
foreach(bad IN LISTS metree_bad_inputs)
  get_filename_component(stem ${bad} NAME_WE)
  file(STRINGS ${bad} expect_line LIMIT_COUNT 1 REGEX "^# expect: ")
  string(REGEX REPLACE "^# expect: (E[0-9]+).*" "\\1" code "${expect_line}")
  add_test(NAME cli.refuse.${stem}
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> -DARGS=fit|${bad} -DEXPECT_STATUS=3
                   -DEXPECT_OUTPUT=error\\[${code}\\] -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake)
  set_tests_properties(cli.refuse.${stem} PROPERTIES LABELS cli)
endforeach()

add_test(NAME cli.usage.no_command
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> -DARGS= -DEXPECT_STATUS=2
                 -DEXPECT_OUTPUT=subcommand -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake)
add_test(NAME cli.usage.unknown_topic
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> -DARGS=explain|nothing -DEXPECT_STATUS=2
                 -DEXPECT_OUTPUT=refinement -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake)
add_test(NAME cli.explain.refinement COMMAND metree_cli explain refinement)
set_tests_properties(cli.explain.refinement PROPERTIES PASS_REGULAR_EXPRESSION "pyramid \\(24 orientations\\)")
add_test(NAME cli.version COMMAND metree_cli --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^metree [0-9]+\\.[0-9]+\\.[0-9]+")
set_tests_properties(cli.usage.no_command cli.usage.unknown_topic cli.explain.refinement cli.version
                     PROPERTIES LABELS cli)
