# The check benchmark (bench/check/README.md): metree check against CGAL's Delaunay triangulation of the
# same points. Only with -DMETREE_BUILD_CHECK_BENCH=ON (the dev and ci presets set it); it is no test, but
# with --reference it exits 1 when the fast checkers' report differs from the reference's, and one ctest
# runs it so on a small invalid mesh of another generator's, so that the benchmark keeps building and working.
add_executable(metree_check_bench check_bench.cpp)
target_link_libraries(metree_check_bench PRIVATE metree::pipeline metree_warnings)

if(METREE_BUILD_TESTS)
  add_test(NAME bench.check.reference_agrees
           COMMAND metree_check_bench gmsh-overlap ${PROJECT_SOURCE_DIR}/tests/data/foreign/gmsh-invalid-overlap-seed1/shrunk.msh
                   --threads 2 --reference)
endif()
