# The balance benchmark against p4est (bench/README.md). Only with -DMETREE_BUILD_BENCH=ON (the dev and
# ci presets set it): it needs Debian's libp4est-dev and OpenMPI's headers. It is no test, but its
# cross-checks are: at a small size, one ctest runs it and fails when any of them answers NO.
#
# Debian's p4est 2.2 ships no pkg-config or CMake file: headers in /usr/include, libp4est and libsc.
# Both are built with MPI (SC_ENABLE_MPI in sc_config.h, libsc links libmpi.so.40), so sc.h includes
# <mpi.h> and the benchmark links MPI; the C API is enough (OpenMPI's C++ bindings are skipped).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
find_path(P4EST_INCLUDE_DIR p8est.h REQUIRED)
find_library(P4EST_LIBRARY p4est REQUIRED)
find_library(SC_LIBRARY sc REQUIRED)

add_library(metree_bench_p4est INTERFACE)
# SYSTEM: p4est's and libsc's headers are not written for our warnings (old-style casts and the like).
target_include_directories(metree_bench_p4est SYSTEM INTERFACE ${P4EST_INCLUDE_DIR})
target_link_libraries(metree_bench_p4est INTERFACE ${P4EST_LIBRARY} ${SC_LIBRARY} MPI::MPI_CXX)

add_executable(metree_balance_bench balance_bench.cpp octree.cpp p4est_replay.cpp anisotropic.cpp)
target_link_libraries(metree_balance_bench PRIVATE metree::metree metree_warnings metree_bench_p4est)

if(METREE_BUILD_TESTS)
  # About 10 s in the ci build (its expensive checks), 2 s in Release: p4est's replay and verdict, the
  # checker, the isotropic run leaf for leaf against p4est, and balance and balance_synchronous node for
  # node against their references. No time is judged.
  add_test(NAME bench.balance.cross_checks
           COMMAND metree_balance_bench --leaves 20000 --reference-leaves 5000 --no-anisotropic)
endif()
