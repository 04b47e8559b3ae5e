cmake_minimum_required(VERSION 3.20)
project(granwave VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# No -ffast-math: bitwise reproducibility across builds and rank counts is a promise.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# -ffp-contract=off: no fused multiply-adds, so every build rounds the same way.
# -fno-math-errno: sqrt needs no errno branch; results are unchanged (IEEE sqrt).
# -fopenmp-simd: honours `#pragma omp simd` (the force pass) without OpenMP threads.
# -fno-trapping-math: floating-point operations never trap (the default environment), so
# the branch-free contact kernel may compute both sides of a select; values are unchanged.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-math-errno -fno-trapping-math
                    -fopenmp-simd)
# The force pass vectorises to the widest vectors the build machine has (AVX-512 here).
# Vector lanes round exactly like scalar code (no contraction, no reassociation), so the
# results are the same bits either way; turn this off to build for other machines.
option(GRANWAVE_NATIVE "Optimise for the build machine's CPU (-march=native)" ON)
if(GRANWAVE_NATIVE)
  add_compile_options(-march=native)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(GRANWAVE_BUILD_TESTS "Build the test suite" ON)

find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(WARNING "HDF5 is not the parallel build; install libhdf5-openmpi-dev")
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
# The eigen layer (granwave eigen): Debian's petsc-dev / slepc-dev (PETSc with MUMPS).
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
pkg_check_modules(SLEPC REQUIRED IMPORTED_TARGET SLEPc)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)
# Lattice theory: zhegv for the 6x6 Bloch problems (liblapack-dev).
find_package(LAPACK REQUIRED)

set(GRANWAVE_INCLUDE ${CMAKE_SOURCE_DIR}/include)

add_subdirectory(src)
add_subdirectory(drivers)

if(GRANWAVE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# Benchmarks (docs/performance.md): built when Google Benchmark is there, never run by ctest.
find_package(benchmark QUIET)
option(GRANWAVE_BUILD_BENCHMARKS "Build the benchmarks" ${benchmark_FOUND})
if(GRANWAVE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
