# The command line, run as a user runs it: every bundled example fits and refines (exit 0, counts
# printed), every file of the bad-input catalogue is refused with exit status 3 and its expected error
# code, limits exit 4 and usage errors exit 2.
file(GLOB metree_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.toml ${PROJECT_SOURCE_DIR}/examples/*.poly)
foreach(example IN LISTS metree_examples)
  # The test is named by the whole file name: pyramid.toml and pyramid.poly are two tests.
  get_filename_component(stem ${example} NAME)
  add_test(NAME cli.fit.${stem} COMMAND metree_cli fit ${example})
  set_tests_properties(cli.fit.${stem} PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "The number of macro-elements is [1-9][0-9]*: ")
  # The whole pipeline to the mesh, judged by the exact checkers.
  add_test(NAME cli.refine.${stem} COMMAND metree_cli refine ${example} --quiet)
  set_tests_properties(cli.refine.${stem} PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "The mesh has [1-9][0-9]* elements: .*check: admissible")
endforeach()
# Algorithm 3's loop limit: exit 4, the limit named (mct.toml takes 41 loops).
add_test(NAME cli.limit.smoothing_loops
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli>
                 "-DARGS=refine|${PROJECT_SOURCE_DIR}/examples/mct.toml|--max-smoothing-loops|2"
                 -DEXPECT_STATUS=4 "-DEXPECT_OUTPUT=max_loops = 2" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake)
set_tests_properties(cli.limit.smoothing_loops PROPERTIES LABELS cli)
# CMOS with Omega_me (examples/paper/cmos.toml) settles within 60 loops, admissible, with fewer than
# 10,000 points: 8,934 now, the issue's goal 0.2 of Omega_oct's 62,064 (12,412). Without the first round of
# occupied mid-planes (docs/tessellate.md) it passed 200 loops; with that round's rule 2 allowed to open
# planes it settled with 11,871 points.
add_test(NAME cli.refine.cmos_me_settles
         COMMAND metree_cli refine ${PROJECT_SOURCE_DIR}/examples/paper/cmos.toml --max-smoothing-loops 60 --json --quiet)
set_tests_properties(cli.refine.cmos_me_settles PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
  "\"points\":[0-9]?[0-9]?[0-9]?[0-9],.*\"check\":{\"admissible\":true")
# The Figure 12 loop: refused by the closure's pass limit (exit 4, both feeding regions named), and with
# the pass limit raised past the line limit, by the line limit as before.
set(cascade ${PROJECT_SOURCE_DIR}/tests/data/limits/figure-12-cascade.toml)
foreach(case IN ITEMS "passes|fit|${cascade}|still growing after 64 passes.*slope_one.*slope_two.*--max-grid-passes"
                      "lines|fit|${cascade}|--max-grid-lines|60|--max-grid-passes|100000|needs more than 60 lines along [xyz].*--max-grid-lines")
  string(REPLACE "|" ";" fields "${case}")
  list(POP_FRONT fields name)
  list(POP_BACK fields expect)
  string(REPLACE ";" "|" arguments "${fields}")
  add_test(NAME cli.limit.grid_closure_${name}
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> "-DARGS=${arguments}" -DEXPECT_STATUS=4
                   "-DEXPECT_OUTPUT=${expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake)
  set_tests_properties(cli.limit.grid_closure_${name} PROPERTIES LABELS cli)
endforeach()

# metree refine: its options, its limits (exit 4, the limit named) and its machine-readable summary.
set(mosfet ${PROJECT_SOURCE_DIR}/examples/mosfet.toml)
add_test(NAME cli.refine.json COMMAND metree_cli refine ${mosfet} --json --max-size 0.5)
set_tests_properties(cli.refine.json PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "^{\"device\":\"mosfet\",.*\"leaves\":[1-9][0-9]*,")
# Only the refinement is isotropic: Algorithm 3 on the octree is the same code as on every example
# (cli.refine.*), and took 160 s of the test run here.
add_test(NAME cli.refine.isotropic COMMAND metree_cli refine ${mosfet} --isotropic --max-asinh-difference 100 --no-smoothing --quiet)
set_tests_properties(cli.refine.isotropic PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "\\(isotropic refinement\\)")
foreach(case IN ITEMS "max_depth|--max-depth|2|max_depth 2 reached" "max_points|--max-points|500|max_points 500 reached")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 option)
  list(GET fields 2 value)
  list(GET fields 3 expect)
  add_test(NAME cli.limit.${name}
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> "-DARGS=refine|${mosfet}|${option}|${value}"
                   -DEXPECT_STATUS=4 "-DEXPECT_OUTPUT=${expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake)
  set_tests_properties(cli.limit.${name} PROPERTIES LABELS cli)
endforeach()
foreach(case IN ITEMS "bad_length|--max-size|abc|--max-size" "two_lengths|--max-size|0.1,0.2|one length or three"
                      "negative_length|--min-size|-1|positive" "bad_balance|--balance|fast|balance")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 option)
  list(GET fields 2 value)
  list(GET fields 3 expect)
  add_test(NAME cli.usage.refine_${name}
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> "-DARGS=refine|${mosfet}|${option}|${value}"
                   -DEXPECT_STATUS=2 "-DEXPECT_OUTPUT=${expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake)
  set_tests_properties(cli.usage.refine_${name} PROPERTIES LABELS cli)
endforeach()

file(GLOB metree_bad_inputs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/bad/*.toml ${PROJECT_SOURCE_DIR}/tests/data/bad/*.poly)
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

# metree explain leaf on leaves worked out by hand (explain_leaf.py says how): Theorem 4's failing
# polygon, its sphere and the point inside, exactly; the points Algorithm 3 inserts, one or two.
find_program(METREE_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
foreach(case IN ITEMS thin_brick ecl_slab tall_prism flat_prism)
  add_test(NAME cli.explain.leaf.${case}
           COMMAND ${METREE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/explain_leaf.py $<TARGET_FILE:metree_cli> ${case})
  # The script's exit status decides (a PASS_REGULAR_EXPRESSION would override it, and its failure
  # messages name the case too).
  set_tests_properties(cli.explain.leaf.${case} PROPERTIES LABELS cli)
endforeach()
# The re-execution with glibc.malloc.hugetlb=1 (docs/cli.md): reported, kept off where asked, and the
# same mesh either way.
add_test(NAME cli.mesh.huge_pages
         COMMAND ${METREE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/huge_pages.py $<TARGET_FILE:metree_cli>
                 ${PROJECT_SOURCE_DIR}/examples/pyramid.toml)
set_tests_properties(cli.mesh.huge_pages PROPERTIES LABELS cli)
# A leaf that is no leaf is invalid input (exit 3), the option and the reason named; half-extents of
# 2^50 or more a limit (exit 4); a missing option a usage error (exit 2).
set(prism_key "###.....#.........#.#.....#")
metree_status_tests(cli.explain.leaf_refused LABELS cli CASES
  "type|explain|leaf|--type|wedge|--half-extents|1,1,1|--key|${prism_key}|3|--type: 'wedge' is no element type"
  "key_length|explain|leaf|--type|prism|--half-extents|1,1,1|--key|###|3|--key: '###' has 3 characters, not 27"
  "key_character|explain|leaf|--type|prism|--half-extents|1,1,1|--key|###.....#.........#.#.....x|3|character 26 is 'x'"
  "extents_zero|explain|leaf|--type|prism|--half-extents|1,0,1|--key|${prism_key}|3|not three positive integers"
  "extents_fraction|explain|leaf|--type|prism|--half-extents|1,1.5,1|--key|${prism_key}|3|not three integers"
  "extents_common_factor|explain|leaf|--type|prism|--half-extents|2,2,2|--key|${prism_key}|3|has a common factor"
  "extents_limit|explain|leaf|--type|prism|--half-extents|1,1,4611686018427387904|--key|${prism_key}|4|must be below 2\\^50"
  "corners|explain|leaf|--type|brick|--half-extents|1,1,1|--key|${prism_key}|3|are those of no brick in any orientation"
  "brick_centre|explain|leaf|--type|brick|--half-extents|1,1,1|--key|#.#...#.#....#....#.#...#.#|3|position 13 \\(1, 1, 1\\) is no corner"
  "missing_key|explain|leaf|--type|prism|--half-extents|1,1,1|2|explain leaf needs --type, --half-extents and --key")

# metree mesh (docs/cli.md): runs on small examples into fixture directories, then each claim is its own
# test on them: every file written, byte-identical from run to run, read by meshio (both MSH versions,
# VTU) and Gmsh, judged admissible by metree check with the box data, --tets-only with the same box
# data, --json; failing runs (exit 3, exit 4) leave no directory and an existing one as it was.
set(mesh_test ${CMAKE_CURRENT_SOURCE_DIR}/mesh_test.cmake)
set(mesh_out ${CMAKE_CURRENT_BINARY_DIR}/mesh)
# The runs below write into it concurrently: it must exist before any of them starts.
file(MAKE_DIRECTORY ${mesh_out})
set(mesh_files "edges.csv|mesh.msh|mesh.vtu|points.csv|summary.json|volumes.csv")
set(examples ${PROJECT_SOURCE_DIR}/examples)
foreach(case IN ITEMS "pyramid|${examples}/pyramid.toml" "pyramid_again|${examples}/pyramid.toml"
                      "pyramid_2.2|${examples}/pyramid.toml|--msh-version|2.2"
                      "pyramid_tets|${examples}/pyramid.toml|--tets-only"
                      "trench|${examples}/trench.toml" "trench_tets|${examples}/trench.toml|--tets-only"
                      "mosfet|${examples}/mosfet.toml|--max-asinh-difference|100")
  string(REPLACE "|" ";" fields "${case}")
  list(POP_FRONT fields name)
  string(REPLACE ";" "|" arguments "mesh;${fields};--quiet")
  add_test(NAME cli.mesh.run.${name}
           COMMAND ${CMAKE_COMMAND} -DMODE=run -DMETREE=$<TARGET_FILE:metree_cli> "-DARGS=${arguments}" -DDIR=${mesh_out}/${name}
                   "-DFILES=${mesh_files}" -DEXISTING=$<STREQUAL:${name},pyramid_again> -P ${mesh_test})
  set_tests_properties(cli.mesh.run.${name} PROPERTIES LABELS cli FIXTURES_SETUP mesh_${name})
endforeach()

add_test(NAME cli.mesh.identical
         COMMAND ${CMAKE_COMMAND} -DMODE=identical -DDIR=${mesh_out}/pyramid -DOTHER=${mesh_out}/pyramid_again -P ${mesh_test})
set_tests_properties(cli.mesh.identical PROPERTIES LABELS cli FIXTURES_REQUIRED "mesh_pyramid;mesh_pyramid_again")

# Every example meshes to byte-identical files on one thread and on two (--threads, docs/cli.md).
foreach(example IN LISTS metree_examples)
  get_filename_component(stem ${example} NAME)
  string(REPLACE "." "_" stem ${stem})
  foreach(threads 1 2)
    add_test(NAME cli.mesh.threads_run.${stem}.${threads}
             COMMAND ${CMAKE_COMMAND} -DMODE=run -DMETREE=$<TARGET_FILE:metree_cli> "-DARGS=mesh|${example}|--quiet|--threads|${threads}"
                     -DDIR=${mesh_out}/threads_${stem}_${threads} "-DFILES=${mesh_files}" -P ${mesh_test})
    set_tests_properties(cli.mesh.threads_run.${stem}.${threads} PROPERTIES LABELS cli FIXTURES_SETUP threads_${stem}_${threads})
  endforeach()
  add_test(NAME cli.mesh.threads_agree.${stem}
           COMMAND ${CMAKE_COMMAND} -DMODE=identical -DDIR=${mesh_out}/threads_${stem}_1 -DOTHER=${mesh_out}/threads_${stem}_2 -P ${mesh_test})
  set_tests_properties(cli.mesh.threads_agree.${stem} PROPERTIES LABELS cli FIXTURES_REQUIRED "threads_${stem}_1;threads_${stem}_2")
endforeach()

find_program(METREE_GMSH gmsh)
foreach(case IN ITEMS "pyramid|box_volume" "pyramid_2.2|box_volume" "pyramid_tets|box_volume" "trench_tets|box_volume"
                      "mosfet|box_volume|net_doping")
  string(REPLACE "|" ";" fields "${case}")
  list(POP_FRONT fields name)
  add_test(NAME cli.mesh.meshio.${name} COMMAND ${METREE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mesh_reads.py ${mesh_out}/${name} ${fields})
  set_tests_properties(cli.mesh.meshio.${name} PROPERTIES LABELS cli FIXTURES_REQUIRED mesh_${name})
endforeach()
foreach(name IN ITEMS pyramid pyramid_2.2 pyramid_tets)
  add_test(NAME cli.mesh.gmsh.${name} COMMAND ${CMAKE_COMMAND} -DMODE=gmsh -DGMSH=${METREE_GMSH} -DDIR=${mesh_out}/${name} -P ${mesh_test})
  set_tests_properties(cli.mesh.gmsh.${name} PROPERTIES LABELS cli FIXTURES_REQUIRED mesh_${name})
endforeach()
foreach(name IN ITEMS pyramid pyramid_2.2 pyramid_tets trench trench_tets mosfet)
  set(dir ${mesh_out}/${name})
  add_test(NAME cli.mesh.check.${name}
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli>
                   "-DARGS=check|${dir}/mesh.msh|--edges|${dir}/edges.csv|--volumes|${dir}/volumes.csv|--quiet" -DEXPECT_STATUS=0
                   "-DEXPECT_OUTPUT=mesh.msh: admissible \\(0 violations, 0 round-off\\)" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake)
  set_tests_properties(cli.mesh.check.${name} PROPERTIES LABELS cli FIXTURES_REQUIRED mesh_${name})
endforeach()
# --tets-only changes no box-method data: the added diagonals have zero coupling, so edges.csv and
# volumes.csv are the mixed mesh's, byte for byte.
foreach(example IN ITEMS pyramid trench)
  foreach(file IN ITEMS edges.csv volumes.csv points.csv)
    add_test(NAME cli.mesh.tets_only_box_data.${example}.${file}
             COMMAND ${CMAKE_COMMAND} -DMODE=same_file -DDIR=${mesh_out}/${example} -DOTHER=${mesh_out}/${example}_tets -DFILE=${file}
                     -P ${mesh_test})
    set_tests_properties(cli.mesh.tets_only_box_data.${example}.${file} PROPERTIES LABELS cli
                         FIXTURES_REQUIRED "mesh_${example};mesh_${example}_tets")
  endforeach()
endforeach()

add_test(NAME cli.mesh.json
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli>
                 "-DARGS=mesh|${examples}/locos.toml|--json|-o|${mesh_out}/locos_json" -DEXPECT_STATUS=0
                 "-DEXPECT_OUTPUT=^{\n  \"metree_version\": \"[0-9.]+\",\n  \"input\": {\n    \"file\": \"[^\"]*locos.toml\",\n    \"sha256\": \"[0-9a-f]+\".*\"counts\": {\n    \"points\": [1-9][0-9]*,.*\"check\": {\n    \"run\": true,\n    \"admissible\": true,.*\"run\": {\n    \"seconds\""
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake)
set_tests_properties(cli.mesh.json PROPERTIES LABELS cli)

# Failing runs: bad input (exit 3) and a limit (exit 4) leave no directory and an existing one as it was.
set(bad_input ${PROJECT_SOURCE_DIR}/tests/data/bad/face-collinear.toml)
foreach(case IN ITEMS "bad_input|mesh|${bad_input}|3|error\\[E[0-9]+\\]" "limit|mesh|${examples}/trench.toml|--max-points|300|4|max_points 300 reached")
  string(REPLACE "|" ";" fields "${case}")
  list(POP_FRONT fields name)
  list(POP_BACK fields expect)
  list(POP_BACK fields status)
  string(REPLACE ";" "|" arguments "${fields}")
  foreach(existing IN ITEMS 0 1)
    add_test(NAME cli.mesh.fails.${name}.existing_${existing}
             COMMAND ${CMAKE_COMMAND} -DMODE=fails -DMETREE=$<TARGET_FILE:metree_cli> "-DARGS=${arguments}" -DEXISTING=${existing}
                     -DDIR=${mesh_out}/failed_${name}_${existing} -DEXPECT_STATUS=${status} "-DEXPECT_OUTPUT=${expect}" -P ${mesh_test})
    set_tests_properties(cli.mesh.fails.${name}.existing_${existing} PROPERTIES LABELS cli)
  endforeach()
endforeach()
add_test(NAME cli.usage.mesh_msh_version
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> "-DARGS=mesh|${examples}/pyramid.toml|--msh-version|3|-o|${mesh_out}/usage"
                 -DEXPECT_STATUS=2 "-DEXPECT_OUTPUT=--msh-version: 3 not in" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake)
set_tests_properties(cli.usage.mesh_msh_version PROPERTIES LABELS cli)

# metree solve (docs/solve.md): on the resistor the box method is exact for its linear solution, so the
# current is area / length = 1/4 to round-off; the M-matrix verdict is decided exactly.
set(resistor ${PROJECT_SOURCE_DIR}/examples/resistor.toml)
add_test(NAME cli.solve.resistor COMMAND metree_cli solve ${resistor} --contact cathode=1 --quiet
         -o ${CMAKE_CURRENT_BINARY_DIR}/resistor-potentials.csv)
set_tests_properties(cli.solve.resistor PROPERTIES LABELS "cli;solve" PASS_REGULAR_EXPRESSION
  "contact 'anode': [1-9][0-9]* points, 0 V \\(default\\), current -0\\.(25[^0-9]|2500000000|2499999999).*contact 'cathode': [1-9][0-9]* points, 1 V, current 0\\.(25[^0-9]|2500000000|2499999999).*M-matrix: yes.*potentials written to")
add_test(NAME cli.solve.json COMMAND metree_cli solve ${resistor} --contact anode=-1/2 --contact cathode=0.5 --json)
set_tests_properties(cli.solve.json PROPERTIES LABELS "cli;solve" PASS_REGULAR_EXPRESSION
  "\"current\":0\\.(25|2500000000[0-9]*|2499999999[0-9]*),\"name\":\"cathode\".*\"m_matrix\":{\"free_rows\":[1-9][0-9]*,\"holds\":true")
# Each case: the kind (usage: exit 2, refuse: exit 3), the name, the arguments after `solve`, the output expected.
foreach(case IN ITEMS "usage|bad_contact|${resistor}|--contact|cathode|NAME=V"
                      "usage|bad_voltage|${resistor}|--contact|cathode=one|not an exact number"
                      "usage|twice|${resistor}|--contact|cathode=1|--contact|cathode=2|given twice"
                      "refuse|unknown_contact|${resistor}|--contact|gate=1|error\\[E1206\\]: --contact gate: the device has no contact 'gate' \\(its contacts: anode, cathode\\)"
                      "refuse|contact_inside|${PROJECT_SOURCE_DIR}/tests/data/solve/contact-inside.toml|contact-inside.toml:10: error\\[E1201\\]: contact 'probe'"
                      "refuse|floating_region|${PROJECT_SOURCE_DIR}/tests/data/solve/floating-island.toml|error\\[E1203\\]: no contact reaches the part of the device in region\\(s\\) 'island'")
  string(REPLACE "|" ";" fields "${case}")
  list(POP_FRONT fields kind name)
  list(POP_BACK fields expect)
  string(REPLACE ";" "|" args "${fields}")
  if(kind STREQUAL "usage")
    set(status 2)
  else()
    set(status 3)
  endif()
  add_test(NAME cli.${kind}.solve_${name}
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> "-DARGS=solve|${args}"
                   -DEXPECT_STATUS=${status} "-DEXPECT_OUTPUT=${expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake)
  set_tests_properties(cli.${kind}.solve_${name} PROPERTIES LABELS "cli;solve")
endforeach()
add_test(NAME cli.limit.solve_unknowns
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> "-DARGS=solve|${resistor}|--max-unknowns|1"
                 -DEXPECT_STATUS=4 "-DEXPECT_OUTPUT=max_unknowns = 1 \\(raise it with --max-unknowns\\)"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake)
set_tests_properties(cli.limit.solve_unknowns PROPERTIES LABELS "cli;solve")
# The MOSFET with its four contacts (examples/mosfet.toml): mixed cells, interfaces, the exact verdict.
add_test(NAME cli.solve.mosfet COMMAND metree_cli solve ${mosfet} --contact drain=1 --contact gate=1 --quiet)
set_tests_properties(cli.solve.mosfet PROPERTIES LABELS "cli;solve" PASS_REGULAR_EXPRESSION
  "contact 'gate': [1-9][0-9]* points, 1 V, current .*contact 'substrate': [1-9][0-9]* points, 0 V \\(default\\).*M-matrix: yes")
