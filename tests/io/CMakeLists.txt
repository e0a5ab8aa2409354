file(GLOB metree_io_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*_properties.cpp)
metree_stage_tests(io ${metree_io_test_sources})
target_compile_definitions(metree_io_tests PRIVATE METREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
find_package(ZLIB REQUIRED)
target_link_libraries(metree_io_tests PRIVATE ZLIB::ZLIB)  # binary_writers.hpp compresses
find_path(MPFR_INCLUDE_DIR mpfr.h REQUIRED)  # IO-6's nearest doubles
find_library(MPFR_LIBRARY mpfr REQUIRED)
target_include_directories(metree_io_tests SYSTEM PRIVATE ${MPFR_INCLUDE_DIR})
target_link_libraries(metree_io_tests PRIVATE ${MPFR_LIBRARY})

# The real clients (docs/io.md, "Tests"): the sample mesh written by metree, read by meshio and gmsh.
add_executable(metree_io_write_samples write_samples.cpp)
target_link_libraries(metree_io_write_samples PRIVATE metree_testing metree_warnings)
set(samples ${CMAKE_CURRENT_BINARY_DIR}/samples)
add_test(NAME io.clients.write_samples COMMAND metree_io_write_samples ${samples})
set_tests_properties(io.clients.write_samples PROPERTIES LABELS io FIXTURES_SETUP io_samples)
find_program(METREE_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME io.clients.meshio COMMAND ${METREE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/meshio_reads.py ${samples})
find_program(METREE_GMSH gmsh)
add_test(NAME io.clients.gmsh COMMAND ${CMAKE_COMMAND} -DGMSH=${METREE_GMSH} -DDIR=${samples} -P ${CMAKE_CURRENT_SOURCE_DIR}/gmsh_loads.cmake)
set_tests_properties(io.clients.meshio io.clients.gmsh PROPERTIES LABELS io FIXTURES_REQUIRED io_samples)

set(expect_status ${PROJECT_SOURCE_DIR}/tests/cli/expect_status.cmake)

# Gmsh and meshio write the sample in every variant they have (binary, compressed, partitioned, legacy
# VTK, Medit); metree check reads each as admissible. tests/io/formats_test.cpp compares the kept copies
# (VTK's too) with the sample cell by cell.
add_test(NAME io.clients.formats
         COMMAND ${METREE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/formats_clients.py $<TARGET_FILE:metree_cli> ${samples}
                 ${CMAKE_CURRENT_BINARY_DIR}/formats)
set_tests_properties(io.clients.formats PROPERTIES LABELS "io;cli" FIXTURES_REQUIRED io_samples)

# The catalogue of broken binary and compressed files (data/bad/make.py), named CODE-what: each refused
# with exit status 3, its code and its place (file:line, or file:offset N inside binary data).
file(GLOB broken_mesh_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/E*)
foreach(file IN LISTS broken_mesh_files)
  get_filename_component(name ${file} NAME)
  string(SUBSTRING ${name} 0 5 code)
  add_test(NAME io.bad.${name}
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> "-DARGS=check|${file}" -DEXPECT_STATUS=3
                   "-DEXPECT_OUTPUT=/${name}:(offset [0-9]+|[0-9]+): error\\[${code}\\]: " -P ${expect_status})
  set_tests_properties(io.bad.${name} PROPERTIES LABELS "io;cli")
endforeach()

# metree check on the sample (admissible, exit 0, also through points.csv and as .vtu) and on each
# hand-made broken mesh (exit 1, the class named).
foreach(file mesh-4.1.msh mesh-2.2.msh mesh.vtu)
  add_test(NAME io.check.sample.${file}
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> "-DARGS=check|${samples}/${file}" -DEXPECT_STATUS=0
                   "-DEXPECT_OUTPUT=: admissible \\(0 violations, 0 round-off\\)" -P ${expect_status})
  set_tests_properties(io.check.sample.${file} PROPERTIES LABELS "io;cli" FIXTURES_REQUIRED io_samples)
endforeach()
foreach(case IN ITEMS "flipped-tetrahedron|conformity: inverted cell: 1" "t-junction|conformity: hanging point: 2"
                      "moved-vertex|delaunay: point inside circumsphere: [1-9]"
                      "missing-interface-face|conformity: partly covered face: 2"
                      "obtuse-interface|theorem 4 \\(interface\\): point inside diametral sphere: [1-9]"
                      "non-delaunay-pair|delaunay: point inside circumsphere: 2")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 expect)
  add_test(NAME io.check.broken.${name}
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:metree_cli> "-DARGS=check|${samples}-broken/${name}.msh" -DEXPECT_STATUS=1
                   "-DEXPECT_OUTPUT=${expect}.*: not admissible" -P ${expect_status})
  set_tests_properties(io.check.broken.${name} PROPERTIES LABELS "io;cli" FIXTURES_REQUIRED io_samples)
endforeach()
# The exit statuses of metree check: a broken file 3 (with its code), a missing one 5, a bad option 2,
# round-off below --tolerance exit 0 (moved-vertex's violations have relative sizes near 1.3e-6).
set(broken_vtu ${CMAKE_CURRENT_SOURCE_DIR}/data/bad-cell-type.vtu)
metree_status_tests(io.check.status LABELS io cli FIXTURES io_samples CASES
  "bad_file|check|${broken_vtu}|3|error\\[E1007\\]" "missing_file|check|${samples}/none.msh|5|cannot open"
  "unknown_format|check|${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt|3|error\\[E1001\\]"
  "bad_tolerance|check|${samples}/mesh.vtu|--tolerance|abc|2|--tolerance"
  "tolerance_large|check|${samples}-broken/moved-vertex.msh|--tolerance|1e-5|0|admissible \\(0 violations, [1-9][0-9]* round-off\\)"
  "tolerance_small|check|${samples}-broken/moved-vertex.msh|--tolerance|1e-7|1|not admissible \\(22 violations"
  "json|check|${samples}/mesh-4.1.msh|--json|0|\"admissible\": true"
  "box_data|check|${samples}-pair/mesh.msh|--volumes|${samples}-pair/volumes.csv|--edges|${samples}-pair/edges.csv|0|volume 1.000000 \\(1\\), box volumes 1.000000 \\(1\\), largest box volume disagreement none, largest coupling disagreement none"
  "box_data_bad|check|${samples}-pair-bad/mesh.msh|--volumes|${samples}-pair-bad/volumes.csv|--edges|${samples}-pair-bad/edges.csv|1|largest box volume disagreement 1.000000 \\(1\\), largest coupling disagreement 2.000000 \\(2\\)\n.*box data: box volume differs from the mesh's own: 1\n    point 0: box volume 0.000000 \\(0\\), the mesh's own 0.125000 \\(1/8\\)\n.*box data: box volumes differ from the cells' volume: 1\n    DeltaVolume = -0.125000 \\(-1/8\\).*box data: coupling differs from the mesh's own: 1\n    edge 0-1: coupling -0.250000 \\(-1/4\\), the mesh's own 0.250000 \\(1/4\\).*box data: negative coupling: 1"
  "box_data_rounded|check|${samples}-pair-rounded/mesh.msh|--edges|${samples}-pair-rounded/edges.csv|1|largest coupling disagreement 0.000000 \\(1/2500000\\)\n.*box data: coupling differs from the mesh's own: 12\n.*not admissible \\(24 violations"
  "box_data_round_off|check|${samples}-pair-rounded/mesh.msh|--edges|${samples}-pair-rounded/edges.csv|--tolerance|1e-6|0|round-off box data: coupling differs from the mesh's own: 12\n.*: admissible \\(0 violations, 24 round-off\\)"
  "box_data_broken|check|${samples}-pair/mesh.msh|--volumes|${samples}-pair/edges.csv|3|error\\[E1030\\]"
  "quiet|check|${samples}-broken/t-junction.msh|--quiet|1|^[^\n]*t-junction.msh: not admissible \\([0-9]+ violations, 0 round-off\\)\n$")

# TetGen, a real client, meshes examples/pyramid.poly; metree check judges it. Pinned: the verdict classes
# (not the counts), so that a regression in the readers or checkers shows (tetgen_verdict.cmake says why
# these). Without -A TetGen writes no regions: the interfaces are then known only from its .face file,
# and the same interface violations must still be found; with the .face file removed they are not.
find_program(METREE_TETGEN tetgen)
foreach(case IN ITEMS "regions|-pq1.2AaY|keep|theorem 4 (interface): point inside diametral sphere+voronoi: vertex outside its region"
                      "faces_only|-pq1.2aY|keep|theorem 4 (interface): point inside diametral sphere"
                      "no_faces|-pq1.2aY|remove|")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 switches)
  list(GET fields 2 face_file)
  list(GET fields 3 pinned)
  add_test(NAME io.clients.tetgen.${name}
           COMMAND ${CMAKE_COMMAND} -DTETGEN=${METREE_TETGEN} -DMETREE=$<TARGET_FILE:metree_cli> -DPOLY=${PROJECT_SOURCE_DIR}/examples/pyramid.poly
                   -DDIR=${CMAKE_CURRENT_BINARY_DIR}/tetgen-${name} -DSWITCHES=${switches} -DFACE_FILE=${face_file} "-DPINNED=${pinned}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tetgen_verdict.cmake)
  set_tests_properties(io.clients.tetgen.${name} PROPERTIES LABELS io)
endforeach()

# The fast checkers against the reference on a real client's mesh: TetGen -pqAa of the pyramid device
# (about 5,000 tetrahedra, decimals of 16 digits: the 512-bit lattice path, with interface violations),
# judged with 1 and 2 threads and with --reference; the three JSON reports must be byte for byte equal.
add_test(NAME io.clients.tetgen.fast_equals_reference
         COMMAND ${CMAKE_COMMAND} -DTETGEN=${METREE_TETGEN} -DMETREE=$<TARGET_FILE:metree_cli> -DPOLY=${PROJECT_SOURCE_DIR}/examples/pyramid.poly
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/tetgen-fast-reference -P ${CMAKE_CURRENT_SOURCE_DIR}/tetgen_fast_reference.cmake)
set_tests_properties(io.clients.tetgen.fast_equals_reference PROPERTIES LABELS "io;check")
