#!/usr/bin/env bash
# The Google Benchmark kernels (benchmarks/bench_kernels.cpp) with repetitions; prints
# the median of each case (docs/performance.md, "Kernel benchmarks"). Repetitions of
# all cases are run in random interleaved order, so that a slow spell of the shared
# machine spreads over the cases instead of hitting one.
#
#   scripts/bench_kernels.sh [--build DIR] [REPETITIONS] [extra --benchmark_* flags]
# Also writes the full results as JSON to $KERNELS_JSON (default
# /tmp/granwave-kernels-<timestamp>.json), the input of scripts/bench_weak_scaling.py.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="$ROOT/build"
if [[ "${1:-}" == "--build" ]]; then BUILD="$2"; shift 2; fi
REPS="${1:-5}"
[[ $# -gt 0 ]] && shift
STAMP="$(date +%Y%m%d-%H%M%S)"
FROZEN="/tmp/bench-kernels-$STAMP"
KERNELS_JSON="${KERNELS_JSON:-/tmp/granwave-kernels-$STAMP.json}"
cp "$BUILD/bin/bench_kernels" "$FROZEN"
SRC="$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$BUILD/CMakeCache.txt" 2>/dev/null || true)"
if [[ -n "$SRC" ]] && git -C "$SRC" rev-parse --git-dir > /dev/null 2>&1; then
  COMMIT="$(git -C "$SRC" log -1 --format='%h %ad' --date=iso)"
  [[ -z "$(git -C "$SRC" status --porcelain -- src include drivers CMakeLists.txt)" ]] ||
    COMMIT+=" (working tree differs in src/, include/, drivers/ or CMakeLists.txt)"
else
  COMMIT="unknown: $BUILD was configured from ${SRC:-?}, not a git checkout"
  [[ -f "$SRC/.bench-commit" ]] && COMMIT="$(cat "$SRC/.bench-commit") (export in $SRC)"
fi
echo "granwave commit: $COMMIT; binary $FROZEN"
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc --all) cores; $(date -Iseconds); load $(cut -d' ' -f1-3 /proc/loadavg)"
GRANWAVE_INPUTS="$ROOT/inputs" "$FROZEN" --benchmark_repetitions="$REPS" \
  --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true --benchmark_display_aggregates_only=true \
  --benchmark_out="$KERNELS_JSON" --benchmark_out_format=json "$@" \
  | grep -E '^(Benchmark|---|BM_.*_median)|Run on|Load'
echo "JSON: $KERNELS_JSON"
