# metree generate (docs/generate.md): GEN-1 valid and fit, GEN-2 deterministic, GEN-3 the TOML and the
# .poly describe the same regions, GEN-5 every face written once (generate_test.cpp), GEN-4 Gmsh and
# TetGen mesh the .geo and .poly (foreign_test.cmake). The test executable links the generate stage alone (not metree_testing), so that
# it builds as soon as the geometry stage has.
add_executable(metree_generate_tests generate_test.cpp shrink_test.cpp)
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
                      "no_seed|--regions|2|--seed"
                      "invalid_class|--seed|1|--invalid|cracked|unknown invalid class 'cracked'"
                      "invalid_flipped_poly|--seed|1|--invalid|flipped-face|--format|poly|no orientation in --format poly")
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

# --invalid: each class written as TOML is refused by metree fit with its code (exit 3); an unknown class
# and a turned face in a format without orientation are usage errors (generate.usage.* above).
foreach(case IN ITEMS "overlap|E0501" "open|E0406" "non-planar|E0404" "flipped-face|E0409" "repeated-vertex|E0403")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 class)
  list(GET fields 1 code)
  add_test(NAME generate.invalid.${class}
           COMMAND bash -c "\"$1\" generate --seed 11 --regions 4 --invalid ${class} -o \"$2\" && exec \"$1\" fit \"$2\""
                   invalid $<TARGET_FILE:metree_cli> ${CMAKE_CURRENT_BINARY_DIR}/invalid-${class}.toml)
  set_tests_properties(generate.invalid.${class} PROPERTIES LABELS generate
                       PASS_REGULAR_EXPRESSION "invalid-${class}.toml:[0-9]+:[0-9]+: error\\[${code}\\]")
endforeach()

# The differential campaign (scripts/fuzz-generator.sh, docs/generate.md "Campaign") on 5 seeds per tool,
# so that it keeps working, with valid devices and with faulty ones (--invalid); the campaigns themselves
# run outside CI.
foreach(case IN ITEMS "tetgen|-pqA|" "gmsh|-3|" "tetgen|-pA|overlap" "gmsh|-3|non-planar")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 tool)
  list(GET fields 1 switches)
  list(GET fields 2 class)
  set(name ${tool})
  set(invalid "")
  set(said "")
  if(class)
    set(name ${tool}_invalid_${class})
    set(invalid --invalid ${class})
    set(said " --invalid ${class}")
  endif()
  add_test(NAME generate.campaign.${name}
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz-generator.sh ${tool} 5 ${switches} --metree $<TARGET_FILE:metree_cli>
                   --out ${CMAKE_CURRENT_BINARY_DIR}/campaign-${name} ${invalid})
  set_tests_properties(generate.campaign.${name} PROPERTIES LABELS generate TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "fuzz_generator: ${tool} ${switches}${said}: [0-9]+ [^,;]+(, [0-9]+ [^,;]+)*; report in"
                       FAIL_REGULAR_EXPRESSION "Traceback|failed \\(a metree bug\\)")
endforeach()

# metree's verdict on a kept finding of tests/data/foreign/: `metree ARGS` (a |-separated list) exits
# with STATUS and prints something that matches OUTPUT.
function(metree_foreign_verdict name args status output)
  add_test(NAME generate.foreign.${name}
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> "-DARGS=${args}" -DEXPECT_STATUS=${status}
                   "-DEXPECT_OUTPUT=${output}" -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_status.cmake)
  set_tests_properties(generate.foreign.${name} PROPERTIES LABELS generate)
endfunction()

# A finding of the campaign, shrunk and kept (tests/data/foreign/, docs/generate.md): TetGen 1.5 -pqAD2 on
# seed 37 (4 regions), shrunk by metree shrink to 2 regions with integer coordinates (still_fails.sh). Three
# of TetGen's tetrahedra hold vertices inside their circumspheres (relative size 0.16 and 0.22, far above
# round-off); TetGen's own check (-CC) finds a non-Delaunay face too. metree's verdict is pinned, and
# shrinking again gives the same device.
set(finding ${PROJECT_SOURCE_DIR}/tests/data/foreign/tetgen-pqAD2-seed37)
metree_foreign_verdict(tetgen_pqAD2_seed37 "check|--tolerance|1e-9|${finding}/shrunk.1.ele" 1
  "\n  delaunay: point inside circumsphere: 6\n    tetrahedron 1 \\(region 2\\): point inside circumsphere: point 0 \\(-1, -1, 3\\), relative size 0.162727")
# Findings of --invalid against TetGen 1.5.0 (docs/generate.md, "Invalid devices against TetGen"):
# `tetgen -pA` aborts on these ("terminate called after throwing an instance of 'int'", exit 134). Each is
# seed 1 of its class, shrunk by `metree shrink --invalid CLASS --invalid-seed 1` with tetgen-aborts.sh;
# metree refuses each shrunk file with a message and exit 3, and shrinking again gives the same file.
find_program(METREE_TETGEN_FOR_SHRINK tetgen)
foreach(case IN ITEMS "overlap|E0712|an enclosed part of the PLC has neither a region point|3 regions -> 1, 0 entries -> 0, 24 vertices -> 8, 2 coordinates rounded \\(5 runs"
                      "non-planar|E0705|facet is not planar|3 regions -> 2, 0 entries -> 0, 24 vertices -> 16, 2 coordinates rounded \\(10 runs"
                      "repeated-vertex|E0706|polygon repeats a corner|3 regions -> 2, 0 entries -> 0, 24 vertices -> 16, 2 coordinates rounded \\(10 runs")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 class)
  list(GET fields 1 code)
  list(GET fields 2 message)
  list(GET fields 3 shrunk)
  set(dir ${PROJECT_SOURCE_DIR}/tests/data/foreign/tetgen-invalid-${class}-seed1)
  metree_foreign_verdict(tetgen_invalid_${class}_seed1 "fit|${dir}/shrunk.poly" 3 "shrunk.poly:[0-9]+: error\\[${code}\\]: ${message}")
  if(METREE_TETGEN_FOR_SHRINK)
    add_test(NAME generate.foreign.tetgen_invalid_${class}_seed1_shrinks_again
             COMMAND $<TARGET_FILE:metree_cli> shrink ${dir}/device.toml --invalid ${class} --invalid-seed 1 --format poly --quiet
                     -o ${CMAKE_CURRENT_BINARY_DIR}/invalid-${class}.shrunk.poly --until "${PROJECT_SOURCE_DIR}/tests/data/foreign/tetgen-aborts.sh {}")
    set_tests_properties(generate.foreign.tetgen_invalid_${class}_seed1_shrinks_again PROPERTIES LABELS generate TIMEOUT 60
                         PASS_REGULAR_EXPRESSION "shrink: ${shrunk} of the command\\); wrote")
  endif()
endforeach()
# Gmsh 4.8.4 -3 meshes overlapping volumes with exit status 0 (docs/generate.md, "Invalid devices against
# TetGen and Gmsh"): seed 1 of --invalid overlap, shrunk by `metree shrink --invalid overlap --invalid-seed 1`
# with gmsh-accepts.sh to one region and its moved copy. metree's verdict on Gmsh's mesh is pinned.
metree_foreign_verdict(gmsh_invalid_overlap_seed1 "check|${PROJECT_SOURCE_DIR}/tests/data/foreign/gmsh-invalid-overlap-seed1/shrunk.msh" 1
  "\n  conformity: hanging point: 115\n")
# A finding of the campaign with 12 regions (docs/generate.md, "Campaign"): Gmsh 4.8.4 -3 -clmax 0.1 on seed 2
# leaves a node that no element uses, inside a tetrahedron; shrunk by metree shrink to 2 regions
# (still_fails.sh). meshio finds the same unused node. metree's verdict on Gmsh's mesh of the shrunk .geo
# is pinned, and shrinking again gives the same device.
set(orphan ${PROJECT_SOURCE_DIR}/tests/data/foreign/gmsh-orphan-node-seed2)
metree_foreign_verdict(gmsh_orphan_node_seed2 "check|${orphan}/shrunk.msh" 1
  "\n  conformity: hanging point: 1\n    hanging point: tetrahedron 5750 \\(r2\\), point 1999 \\([^)]*\\), which no cell uses\n")
find_program(METREE_GMSH_FOR_SHRINK gmsh)
if(METREE_GMSH_FOR_SHRINK)
  add_test(NAME generate.foreign.gmsh_orphan_node_seed2_shrinks_again
           COMMAND ${CMAKE_COMMAND} -E env METREE=$<TARGET_FILE:metree_cli>
                   $<TARGET_FILE:metree_cli> shrink ${orphan}/device.toml --format geo --quiet -o ${CMAKE_CURRENT_BINARY_DIR}/orphan.shrunk.geo
                   --until "${orphan}/still_fails.sh {}")
  set_tests_properties(generate.foreign.gmsh_orphan_node_seed2_shrinks_again PROPERTIES LABELS generate TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "shrink: 12 regions -> 2, 0 entries -> 0, 79 vertices -> 16, 1 coordinates rounded \\(29 runs of the command\\)")
endif()
if(METREE_TETGEN_FOR_SHRINK)
  add_test(NAME generate.foreign.tetgen_pqAD2_seed37_shrinks_again
           COMMAND ${CMAKE_COMMAND} -E env METREE=$<TARGET_FILE:metree_cli>
                   $<TARGET_FILE:metree_cli> shrink ${finding}/device.toml --format poly --quiet -o ${CMAKE_CURRENT_BINARY_DIR}/seed37.shrunk.poly
                   --until "${finding}/still_fails.sh {}")
  set_tests_properties(generate.foreign.tetgen_pqAD2_seed37_shrinks_again PROPERTIES LABELS generate
                       PASS_REGULAR_EXPRESSION "shrink: 4 regions -> 2, 0 entries -> 0, 25 vertices -> 11, 10 coordinates rounded \\(32 runs of the command\\)")
endif()

# metree shrink on a predicate of its own: the device fails while it holds region r2 (grep finds it), so
# the 6 regions shrink to r2 alone; a command that does not fail on the input is refused (exit 3).
add_test(NAME generate.shrink.keeps_what_fails
         COMMAND ${CMAKE_COMMAND} -DMETREE=$<TARGET_FILE:metree_cli> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/shrink -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/shrink_test.cmake)
set_tests_properties(generate.shrink.keeps_what_fails PROPERTIES LABELS generate TIMEOUT 60)
