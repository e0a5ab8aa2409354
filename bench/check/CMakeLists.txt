# The check benchmark (bench/check/README.md): metree check against CGAL's Delaunay triangulation of the
# same points. Only with -DMETREE_BUILD_CHECK_BENCH=ON; it is no test.
add_executable(metree_check_bench check_bench.cpp)
target_link_libraries(metree_check_bench PRIVATE metree::pipeline metree_warnings)
