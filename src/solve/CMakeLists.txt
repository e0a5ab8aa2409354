# The box-method solver (docs/solve.md): the first client of the box data; it uses only the kernel.
file(GLOB metree_solve_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
metree_stage_library(solve SOURCES ${metree_solve_sources} USES kernel)
# Eigen (Debian libeigen3-dev, header-only) solves the reduced system in doubles; only
# src/solve/linear_solve.cpp includes it, so it stays out of the public headers.
find_path(EIGEN3_INCLUDE_DIR Eigen/SparseCholesky PATH_SUFFIXES eigen3 REQUIRED)
target_include_directories(metree_solve SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR})
