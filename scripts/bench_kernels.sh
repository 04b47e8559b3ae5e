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
source "$ROOT/scripts/bench_common.sh"
describe_build "$BUILD"
echo "granwave commit: $COMMIT; binary $FROZEN"
machine_line
OUT="$(GRANWAVE_INPUTS="$ROOT/inputs" "$FROZEN" --benchmark_repetitions="$REPS" \
  --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true --benchmark_display_aggregates_only=true \
  --benchmark_out="$KERNELS_JSON" --benchmark_out_format=json "$@" 2>&1)"
grep -E '^(Benchmark|---)|Run on|Load|WARNING' <<< "$OUT"
# With repetitions, the medians; a single repetition has no aggregates.
if [[ "$REPS" -gt 1 ]]; then grep -E '^BM_.*_median' <<< "$OUT" | sort; else grep -E '^BM_' <<< "$OUT" | sort; fi
echo "JSON: $KERNELS_JSON"
