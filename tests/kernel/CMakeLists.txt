metree_stage_tests(kernel decimal_test.cpp elementary_enclosures_test.cpp lattice_test.cpp polytope_test.cpp predicates_test.cpp
                   vector_test.cpp)
# The elementary enclosures are judged against MPFR.
find_path(MPFR_INCLUDE_DIR mpfr.h REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
target_include_directories(metree_kernel_tests SYSTEM PRIVATE ${MPFR_INCLUDE_DIR})
target_link_libraries(metree_kernel_tests PRIVATE ${MPFR_LIBRARY})
