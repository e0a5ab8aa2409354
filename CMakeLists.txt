cmake_minimum_required(VERSION 3.25)
project(metree VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact reference implementation of the mixed element tree mesh generator")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(METREE_BUILD_TESTS "Build the unit and property tests" ON)
option(METREE_BUILD_PROOFS "Build the exhaustive proof programs in proofs/" ON)
option(METREE_BUILD_FUZZERS "Build libFuzzer harnesses (needs clang with -fsanitize=fuzzer)" OFF)
option(METREE_SANITIZE "Build everything with AddressSanitizer and UBSan" OFF)
option(METREE_BUILD_BENCH "Build the balance benchmark against p4est in bench/ (needs libp4est-dev)" OFF)
option(METREE_BUILD_CHECK_BENCH "Build the check benchmark against CGAL's Delaunay triangulation in bench/check/" OFF)
option(METREE_PRECOMPILED_HEADERS "Precompile the kernel (CGAL, GMP) and test-framework headers: about half the build time" ON)
option(METREE_UNITY_BUILD "Compile a target's source files together, up to eight in one translation unit: about a third of the build time" ON)
# Files of one target instantiate the same templates of CGAL, GoogleTest and RapidCheck; compiled
# together, each instantiation is compiled once. Files that cannot share a translation unit (two
# implementations of one thing under the same names, as a fast path beside its reference) say so next to
# their target: SKIP_UNITY_BUILD_INCLUSION, or a unity group of their own (docs/testing.md lists them).
set(CMAKE_UNITY_BUILD ${METREE_UNITY_BUILD})

# The stage libraries are static; position-independent code lets the Python module (python/) link them
# into its shared object. -fPIC for every target alike, executables included: the precompiled headers
# are shared between libraries and executables, and GCC refuses a header precompiled with -fPIC in a
# -fPIE compile (CMAKE_POSITION_INDEPENDENT_CODE would give the two). -fno-semantic-interposition keeps
# calls between our own functions direct and inlinable, as in an executable: -fPIC alone made
# `metree refine examples/mct.toml` 28 % slower (docs/performance.md, "Position-independent code").
add_compile_options(-fPIC -fno-semantic-interposition)

include(cmake/metree_options.cmake)

# GMP rationals are the exact number type (include/metree/kernel/number.hpp); CGAL supplies the
# kernel and predicates over them. Boost comes with CGAL.
find_package(CGAL 5.5 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)

add_subdirectory(src)
add_subdirectory(testing)  # shared by the tests and the fuzz harnesses' replays
include(cmake/metree_python.cmake)  # METREE_BUILD_PYTHON: the Python module, a client like src/cli

# Always: the fuzz corpus replays are tests in every build tree, the fuzz preset's included.
enable_testing()
if(METREE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(METREE_WITH_PYTHON)
  add_subdirectory(python)
endif()
if(METREE_BUILD_PROOFS)
  add_subdirectory(proofs)
endif()
add_subdirectory(fuzz)
if(METREE_BUILD_CHECK_BENCH)
  add_subdirectory(bench/check)
endif()
if(METREE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
