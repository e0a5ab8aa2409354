# metree generate (docs/generate.md): GEN-1 valid and fit, GEN-2 deterministic, GEN-3 the TOML and the
# .poly describe the same regions, GEN-5 every face written once (generate_test.cpp), GEN-4 Gmsh and
# TetGen mesh the .geo and .poly (foreign_test.cmake). The test executable links the generate stage alone (not metree_testing), so that
# it builds as soon as the geometry stage has.
add_executable(metree_generate_tests generate_test.cpp)
target_link_libraries(metree_generate_tests PRIVATE metree_generate metree_warnings GTest::gtest_main rapidcheck rapidcheck_gtest)
gtest_discover_tests(metree_generate_tests
  TEST_PREFIX "generate."
  PROPERTIES LABELS "generate" ENVIRONMENT "RC_PARAMS=max_success=80"
  DISCOVERY_TIMEOUT 60)

# GEN-4: Gmsh meshes the .geo and TetGen the .poly of a few seeds, with one region per generated
# region, and metree check reads their meshes (admissible or not: that is their business).
foreach(tool IN ITEMS gmsh tetgen)
  find_program(METREE_${tool} ${tool})
  if(METREE_${tool})
    foreach(seed IN ITEMS 9 11 20)  # each with a box, a triangle, a trapezoid and a pyramid
      add_test(NAME generate.${tool}.seed_${seed}
               COMMAND ${CMAKE_COMMAND} -DMETREE=$<TARGET_FILE:metree_cli> -DTOOL=${tool} -DPROGRAM=${METREE_${tool}}
                       -DSEED=${seed} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${tool}_${seed} -P ${CMAKE_CURRENT_SOURCE_DIR}/foreign_test.cmake)
      set_tests_properties(generate.${tool}.seed_${seed} PROPERTIES LABELS generate TIMEOUT 60)
    endforeach()
  endif()
endforeach()

# The command line: the three formats to stdout and -o, and its usage errors (exit 2).
add_test(NAME generate.cli.toml_fits
         COMMAND ${CMAKE_COMMAND} -DMETREE=$<TARGET_FILE:metree_cli> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
set_tests_properties(generate.cli.toml_fits PROPERTIES LABELS generate TIMEOUT 60)
foreach(case IN ITEMS "bad_feature|--seed|1|--features|boxes,cones|unknown feature 'cones'"
                      "no_feature|--seed|1|--features|,|at least one feature"
                      "zero_regions|--seed|1|--regions|0|--regions"
                      "bad_format|--seed|1|--format|stl|--format"
                      "negative_seed|--seed|-1|--seed: '-1' is no integer"
                      "huge_seed|--seed|18446744073709551616|is no integer from 0 to 18446744073709551615"
                      "bad_seed|--seed|12a|--seed: '12a'"
                      "no_seed|--regions|2|--seed")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(POP_BACK fields expect)
  list(REMOVE_AT fields 0)
  string(REPLACE ";" "|" args "generate;${fields}")
  add_test(NAME generate.usage.${name}
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> "-DARGS=${args}"
                   -DEXPECT_STATUS=2 "-DEXPECT_OUTPUT=${expect}" -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_status.cmake)
  set_tests_properties(generate.usage.${name} PROPERTIES LABELS generate)
endforeach()
