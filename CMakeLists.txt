cmake_minimum_required(VERSION 3.20)
project(granwave VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)
# PROJECT_IS_TOP_LEVEL needs CMake 3.21; false when a parent project add_subdirectory()s us.
set(GRANWAVE_IS_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(GRANWAVE_IS_TOP_LEVEL ON)
endif()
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
# The force pass is compiled for every SIMD target Highway knows on this architecture
# (AVX-512, AVX2, SSE4 and scalar on x86-64) and picks the best the CPU has at run time
# (src/integrate/force_pass_kernels.cpp), so the default build runs on any x86-64 and
# at full speed on each. Vector lanes round exactly like scalar code (no contraction, no
# reassociation), so every target gives the same bits. -march=native adds nothing to the
# force pass; it lets the compiler vectorise the other loops (the integrator, the
# probes) for the build machine, and the binary may then not run on other CPUs.
option(GRANWAVE_NATIVE "Also optimise the code outside the force pass for the build machine's CPU (-march=native)" OFF)
if(GRANWAVE_NATIVE)
  add_compile_options(-march=native)
endif()

# Developer builds (docs/testing.md), both OFF by default and neither used by .ci/run:
# GRANWAVE_SANITIZE=address,undefined instruments everything (scripts/sanitize.sh);
# GRANWAVE_FUZZ=ON builds the libFuzzer targets of tests/fuzz with clang (scripts/fuzz.sh).
set(GRANWAVE_SANITIZE "" CACHE STRING "Build with -fsanitize=<list>, e.g. address,undefined")
if(GRANWAVE_SANITIZE)
  # No recovery: a UBSan report fails the test that triggered it.
  add_compile_options(-fsanitize=${GRANWAVE_SANITIZE} -fno-omit-frame-pointer -g
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${GRANWAVE_SANITIZE})
  # Every executable (the binary, the test programs, the benchmarks) gets a dlclose that
  # keeps Open MPI's and PETSc's plugins loaded until the leak check at exit
  # (scripts/sanitizers/keep_modules_loaded.cpp), exported so that the libraries bind to it.
  # Compiled here, not as a target, so that no target and no installed package carries it.
  set(_keep_loaded ${CMAKE_BINARY_DIR}/sanitize/keep_modules_loaded.o)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/sanitize)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -O2 -fPIC -c
                          ${PROJECT_SOURCE_DIR}/scripts/sanitizers/keep_modules_loaded.cpp
                          -o ${_keep_loaded} RESULT_VARIABLE _keep_loaded_status)
  if(NOT _keep_loaded_status EQUAL 0)
    message(FATAL_ERROR "cannot compile scripts/sanitizers/keep_modules_loaded.cpp")
  endif()
  add_link_options("$<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:${_keep_loaded};LINKER:--export-dynamic-symbol=dlclose>")
endif()
option(GRANWAVE_FUZZ "Build the libFuzzer targets (tests/fuzz); needs clang" OFF)
if(GRANWAVE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRANWAVE_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang)")
  endif()
  # Coverage feedback and ASan/UBSan in every library; the targets link the fuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# build/bin holds the binary and the plotting tools together. Inside another project
# (add_subdirectory, FetchContent) the parent's output directories win.
if(NOT CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
if(NOT CMAKE_ARCHIVE_OUTPUT_DIRECTORY)
  set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
endif()
if(NOT CMAKE_LIBRARY_OUTPUT_DIRECTORY)
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
endif()

# A project that embeds granwave gets the libraries, not our tests and benchmarks.
option(GRANWAVE_BUILD_TESTS "Build the test suite" ${GRANWAVE_IS_TOP_LEVEL})
option(GRANWAVE_INSTALL "Generate the install rules (cmake --install)" ON)

find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C HL)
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
# Run-time SIMD dispatch of the force pass (Debian's libhwy-dev, Google Highway).
find_package(hwy 1.0 CONFIG REQUIRED)

# The command line (CLI11) and its JSON output (nlohmann-json): Debian's libcli11-dev and
# nlohmann-json3-dev, both header-only. Debian 12's CLI11 ships a config file; any other
# install that lacks one is found by its header.
find_package(CLI11 CONFIG QUIET)
if(NOT TARGET CLI11::CLI11)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()
find_package(nlohmann_json 3.9 REQUIRED)

# GRANWAVE_VERSION, the git revision, build type and dependency versions, defined once.
include(cmake/build_info.cmake)

# Where a layer's users find the headers: the source tree and the generated build_info.hpp
# while building (here or in a parent project), include/ below the prefix once installed.
set(GRANWAVE_INCLUDE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                     $<BUILD_INTERFACE:${GRANWAVE_GENERATED_INCLUDE}>
                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

add_subdirectory(src)
add_subdirectory(drivers)
add_subdirectory(python)

# cmake --install: the binary, plotting tools, headers, libraries, granwaveConfig.cmake
# (granwave::granwave) and granwave.pc.
if(GRANWAVE_INSTALL)
  include(cmake/install.cmake)
endif()

if(GRANWAVE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# Benchmarks (docs/performance.md): built when Google Benchmark is there, never run by ctest.
find_package(benchmark QUIET)
set(_benchmarks_default OFF)
if(GRANWAVE_IS_TOP_LEVEL AND benchmark_FOUND)
  set(_benchmarks_default ON)
endif()
option(GRANWAVE_BUILD_BENCHMARKS "Build the benchmarks" ${_benchmarks_default})
if(GRANWAVE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
