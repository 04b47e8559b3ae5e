#!/usr/bin/env bash
# The whole ctest suite on a build instrumented with AddressSanitizer and
# UndefinedBehaviorSanitizer (docs/testing.md). Not part of .ci/run: it takes a long time
# (about three times the normal suite). The build dir defaults to build-sanitize/.
# Usage: scripts/sanitize.sh [BUILD_DIR] [extra ctest arguments...]
#   CXX=clang++ CC=clang scripts/sanitize.sh   builds with clang instead of the default gcc.
#   TARGETS="test_io test_config" scripts/sanitize.sh build-sanitize -L '^(io|config)$'
#     builds only those targets (and what they need), for a partial run.
set -euo pipefail
source_dir=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$source_dir/build-sanitize}
shift || true
supp=$source_dir/scripts/sanitizers
jobs=${JOBS:-2}

launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$source_dir" -B "$build" -DCMAKE_BUILD_TYPE=Release \
      -DGRANWAVE_SANITIZE=address,undefined "${launcher[@]}"
read -r -a targets <<< "${TARGETS:-all}"
cmake --build "$build" -j"$jobs" --target "${targets[@]}"

# Every process the tests start inherits these: the test executables, the granwave binary,
# and the ranks mpirun starts on this machine. halt_on_error: the first report fails the
# test. The suppressions name only Open MPI, PMIx, hwloc, HDF5 and PETSc/SLEPc internals.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0:suppressions=$supp/asan.supp"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
# The consumer programs of the install tests link the sanitized archives: same flags.
export CXXFLAGS="-fsanitize=address,undefined" LDFLAGS="-fsanitize=address,undefined"
# Open MPI refuses root without these (CI and containers run as root).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Instrumented code runs 2-5 times slower: tests/CMakeLists.txt triples every TIMEOUT in
# this build (GRANWAVE_SANITIZE), and the discovered unit tests get 1500 s each.
nice -n 10 ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 1500 "$@" \
  2>&1 | tee "$build/sanitize-ctest.log"
