metree_stage_tests(kernel decimal_test.cpp lattice_test.cpp polytope_test.cpp predicates_test.cpp vector_test.cpp)
