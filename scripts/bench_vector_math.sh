#!/usr/bin/env bash
# Square root and division throughput per element with 256- and 512-bit vectors
# (benchmarks/vector_math_throughput.cpp), with the machine line; docs/performance.md.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
source "$ROOT/scripts/bench_common.sh"
machine_line
out="$(mktemp -d)"
for flags in "-mavx2" "-march=x86-64-v4 -mprefer-vector-width=512"; do
  # shellcheck disable=SC2086  # the flags are words
  g++ -std=c++20 -O3 -ffp-contract=off -fno-math-errno $flags \
    "$ROOT/benchmarks/vector_math_throughput.cpp" -o "$out/vector_math"
  echo "$flags: $("$out/vector_math")"
done
rm -rf "$out"
