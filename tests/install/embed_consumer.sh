#!/usr/bin/env bash
# A parent project that add_subdirectory()s the granwave source tree (tests and benchmarks
# off) and examples/consumer next to it (tests/install/embed/CMakeLists.txt).
# Usage: embed_consumer.sh SOURCE_DIR WORK_DIR compile|full [COMPILER_LAUNCHER]
#   compile: configure, then compile the consumer's main.cpp only (its include paths come
#            from granwave::granwave of the subproject); fast enough for every ctest run.
#   full:    build the whole library inside the parent and run the consumer (~5 min on
#            2 cores without a compiler cache).
set -euo pipefail
source=$1 work=$2 mode=$3 launcher=${4:-}
rm -rf "$work"
launch=()
[ -n "$launcher" ] && launch=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" -DCMAKE_C_COMPILER_LAUNCHER="$launcher")
cmake -G "Unix Makefiles" -S "$source/tests/install/embed" -B "$work" -DGRANWAVE_SOURCE="$source" \
      -DGRANWAVE_BUILD_TESTS=OFF -DGRANWAVE_BUILD_BENCHMARKS=OFF "${launch[@]}" > "$work.configure.log"
case $mode in
  compile)
    make -C "$work/consumer" main.cpp.o
    echo "embed_consumer: main.cpp compiled against the add_subdirectory granwave::granwave" ;;
  full)
    cmake --build "$work" --target pulse_in_a_bar -j2
    "$work/consumer/pulse_in_a_bar" ;;
  *) echo "embed_consumer: mode must be compile or full, got '$mode'"; exit 2 ;;
esac
