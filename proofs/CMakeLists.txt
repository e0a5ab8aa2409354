# Exhaustive proof programs: each prints "proved ID: ..." / "refuted ID: ..." lines and exits non-zero
# when anything is refuted. Run them with `ctest -L proof`.

# closure: regular refinement is closed (Theorem 5 (ii), Section 3.3); the split table matches the
# derivation (proofs/closure.md).
add_executable(metree_proof_closure closure.cpp closure_derivation.cpp)
set_target_properties(metree_proof_closure PROPERTIES
  OUTPUT_NAME closure
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/proofs)
target_link_libraries(metree_proof_closure PRIVATE metree::metree metree_warnings)
add_test(NAME proof.closure COMMAND metree_proof_closure)
# The exit status already fails the test; a line starting with "refuted " fails it too.
set_tests_properties(proof.closure PROPERTIES
  LABELS proof
  FAIL_REGULAR_EXPRESSION "(^|\n)refuted "
  TIMEOUT 120)

# patterns: the pattern table of cut cells (Section 4.2.2, Figure 13): atoms of the six diagonal planes,
# the exact covers of atom sets by the 37 shapes, and decompose() against the derivation on all 2^24
# atom sets (proofs/patterns.md). Reuses the first-principles shapes of closure_derivation.
add_executable(metree_proof_patterns patterns.cpp closure_derivation.cpp)
set_target_properties(metree_proof_patterns PROPERTIES
  OUTPUT_NAME patterns
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/proofs)
target_link_libraries(metree_proof_patterns PRIVATE metree::metree metree_warnings)
add_test(NAME proof.patterns COMMAND metree_proof_patterns)
set_tests_properties(proof.patterns PROPERTIES
  LABELS proof
  FAIL_REGULAR_EXPRESSION "(^|\n)refuted "
  TIMEOUT 120)
