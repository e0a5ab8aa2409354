# Exhaustive proof programs: each prints "proved ID: ..." / "refuted ID: ..." lines and exits non-zero
# when anything is refuted. Run them with `ctest -L proof` (add -V to see the claims).
# Each source file of a proof keeps its own small algebra (Vec, sub, dot): one translation unit per file.
set(CMAKE_UNITY_BUILD OFF)

# The first-principles shapes and symmetries (closure_derivation), shared by the proofs and never by
# the library.
add_library(metree_proof_derivation STATIC closure_derivation.cpp)
target_link_libraries(metree_proof_derivation PUBLIC metree::metree PRIVATE metree_warnings)

# metree_proof(NAME SOURCES...): executable proofs/NAME, ctest test proof.NAME with label proof. The
# exit status fails the test; a line starting with "refuted " fails it too.
function(metree_proof name)
  add_executable(metree_proof_${name} ${ARGN})
  set_target_properties(metree_proof_${name} PROPERTIES
    OUTPUT_NAME ${name}
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/proofs)
  target_link_libraries(metree_proof_${name} PRIVATE metree_proof_derivation metree_warnings)
  # Through run_proof.cmake, which keeps the output in proofs/NAME.out for proof.claims_documented.
  add_test(NAME proof.${name}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:metree_proof_${name}>
            -DOUTPUT=${PROJECT_BINARY_DIR}/proofs/${name}.out -P ${CMAKE_CURRENT_SOURCE_DIR}/run_proof.cmake)
  set_tests_properties(proof.${name} PROPERTIES
    LABELS proof
    FAIL_REGULAR_EXPRESSION "(^|\n)refuted "
    FIXTURES_SETUP proof_outputs
    TIMEOUT 120)
  set_property(GLOBAL APPEND PROPERTY METREE_PROOFS ${name})
endfunction()

# closure: regular refinement is closed (Theorem 5 (ii), Section 3.3); the split table matches the
# derivation (proofs/closure.md).
metree_proof(closure closure.cpp)

# patterns: the pattern table of cut cells (Section 4.2.2, Figure 13): atoms of the six diagonal planes,
# the exact covers of atom sets by the 37 shapes, and decompose() against the derivation on all 2^24
# atom sets (proofs/patterns.md).
metree_proof(patterns patterns.cpp)

# well_shaped: Theorem 6 and Corollary 7 (Section 3.4) and the Contreras-Hitschfeld sqrt(2) remark for
# every pattern class of a 1-irregular brick, with Z3 over the squared edge lengths; the encoding checked
# against exact brute force (proofs/well_shaped.md). Z3 from Debian's libz3-dev (scripts/setup.sh).
find_path(Z3_INCLUDE_DIR z3++.h REQUIRED)
find_library(Z3_LIBRARY z3 REQUIRED)
metree_proof(well_shaped well_shaped.cpp well_shaped_brick.cpp well_shaped_encoding.cpp)
target_include_directories(metree_proof_well_shaped SYSTEM PRIVATE ${Z3_INCLUDE_DIR})
target_link_libraries(metree_proof_well_shaped PRIVATE ${Z3_LIBRARY})
# About 45 s of CPU on one core; the timeout is wall time, and on a loaded machine that is twice as much.
set_tests_properties(proof.well_shaped PROPERTIES TIMEOUT 300)

# theorem_4: Theorem 4 (Section 2) on random exact point sets in 2-D and 3-D, Voronoi vertices computed
# directly against the hull-facet diametral spheres, and check::violates_theorem_4 against both
# (proofs/theorem_4.md).
metree_proof(theorem_4 theorem_4.cpp)

# eccentricity: the eccentricity conditions of Section 3.4 for the 1-irregular right triangular prism and
# the corner-apex pyramid, every closed-face pattern class decided with Z3 (proofs/eccentricity.md).
# The search for a class's exact condition and the table export, shared with brick_table
# (eccentricity_search.hpp, table_export.hpp).
add_library(metree_proof_search STATIC eccentricity_search.cpp table_export.cpp well_shaped_elements.cpp well_shaped_brick.cpp
                                       well_shaped_encoding.cpp)
target_include_directories(metree_proof_search SYSTEM PUBLIC ${Z3_INCLUDE_DIR})
target_link_libraries(metree_proof_search PUBLIC ${Z3_LIBRARY} PkgConfig::GMPXX PRIVATE metree_warnings)
metree_proof(eccentricity eccentricity.cpp)
target_link_libraries(metree_proof_eccentricity PRIVATE metree_proof_search)
set_tests_properties(proof.eccentricity PROPERTIES TIMEOUT 300)

# brick_table: the exact well-shaped set of every closed-face brick class (the table behind Algorithm 3),
# proved with Z3 by the same search and exported with the prism and pyramid tables (well_shaped_table.hpp,
# proofs/well_shaped.md "The table").
metree_proof(brick_table brick_table.cpp)
target_link_libraries(metree_proof_brick_table PRIVATE metree_proof_search)
set_tests_properties(proof.brick_table PROPERTIES TIMEOUT 300)

# claims_documented: every claim id the proof programs print appears in docs/theorems.md (after them:
# it reads their outputs; run alone, ctest runs the proofs first through the fixture).
get_property(metree_proofs GLOBAL PROPERTY METREE_PROOFS)
add_test(NAME proof.claims_documented
  COMMAND ${CMAKE_COMMAND} "-DPROOFS=${metree_proofs}" -DOUTPUT_DIR=${PROJECT_BINARY_DIR}/proofs
          -DDOC=${PROJECT_SOURCE_DIR}/docs/theorems.md -P ${CMAKE_CURRENT_SOURCE_DIR}/claims_documented.cmake)
set_tests_properties(proof.claims_documented PROPERTIES LABELS proof FIXTURES_REQUIRED proof_outputs)
