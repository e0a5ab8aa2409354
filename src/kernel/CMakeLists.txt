# The exact kernel (docs/kernel.md): numbers, exact decimals, the lattice, polytopes, plain mesh and box data.
# GMP rationals are the exact number type (include/metree/kernel/number.hpp); CGAL supplies the kernel
# and predicates over them.
metree_stage_library(kernel SOURCES decimal.cpp elementary_enclosures.cpp lattice.cpp mesh.cpp polytope.cpp predicates.cpp vector.cpp)
# Threads: the deterministic parallel loops of parallel.hpp, which every stage may use.
find_package(Threads REQUIRED)
target_link_libraries(metree_kernel PUBLIC CGAL::CGAL PkgConfig::GMPXX Threads::Threads)
target_compile_definitions(metree_kernel PUBLIC CGAL_USE_GMPXX=1)
