#!/usr/bin/env bash
# cmake --install the build into a fresh prefix, then build examples/consumer against it
# twice - with find_package(granwave) and with `pkg-config --cflags --libs granwave` - and
# run both programs (a short pulse through the C++ API, which checks its own physics).
# Usage: install_and_consume.sh BUILD_DIR SOURCE_DIR WORK_DIR [COMPILER_LAUNCHER]
set -euo pipefail
build=$1 source=$2 work=$3 launcher=${4:-}
prefix=$work/prefix

rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for f in bin/granwave bin/granwave-plot include/granwave/build_info.hpp \
         include/granwave/simulation/simulation.hpp lib/cmake/granwave/granwaveConfig.cmake \
         lib/cmake/granwave/granwaveConfigVersion.cmake lib/pkgconfig/granwave.pc; do
  [ -e "$prefix/$f" ] || { echo "install_and_consume: $prefix/$f was not installed"; exit 1; }
done
"$prefix/bin/granwave" --version

echo "== find_package(granwave) =="
launch=()
[ -n "$launcher" ] && launch=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")
cmake -S "$source/examples/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_BUILD_TYPE=Release "${launch[@]}" > "$work/consumer-configure.log"
cmake --build "$work/consumer" -j2 > "$work/consumer-build.log"
"$work/consumer/pulse_in_a_bar"

echo "== pkg-config granwave =="
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
flags=$(pkg-config --cflags --libs granwave)
# shellcheck disable=SC2086  # the flags are words
${launcher} c++ -std=c++20 -O2 "$source/examples/consumer/main.cpp" $flags -o "$work/pulse_pkg_config"
"$work/pulse_pkg_config"
