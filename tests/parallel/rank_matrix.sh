#!/usr/bin/env bash
# The rank-count matrix: a run under mpirun -n RANKS gives the same run file as one process,
# bit for bit (/signals, /packing, /snapshots, the final /checkpoint), and ends: a branch
# towards a collective taken by some ranks only hangs, and ctest's TIMEOUT then fails it.
# The environment passes through (GRANWAVE_SAMPLE_BATCH_BYTES makes short runs fill and
# write many sample batches, GRANWAVE_DEBUG_JITTER makes ranks' timing differ).
# Usage:
#   rank_matrix.sh relax GRANWAVE INPUT PACKING.h5 [--set ...]       packing for later runs
#   rank_matrix.sh serial GRANWAVE INPUT OUT.h5 [--set ...]          the reference
#   rank_matrix.sh ranks GRANWAVE INPUT RANKS SERIAL.h5 OUT.h5 [--set ...]
set -euo pipefail
mode=$1 granwave=$2 input=$3
shift 3
quiet=(--set output.progress=false)
case "$mode" in
  relax)
    out=$1 && shift
    mkdir -p "$(dirname "$out")" && rm -f "$out"
    "$granwave" relax "$input" "${quiet[@]}" "$@" --out "$out" > /dev/null
    ;;
  serial)
    out=$1 && shift
    mkdir -p "$(dirname "$out")" && rm -f "$out"*
    "$granwave" run "$input" "${quiet[@]}" "$@" --out "$out" > /dev/null
    ;;
  ranks)
    ranks=$1 serial=$2 out=$3 && shift 3
    mkdir -p "$(dirname "$out")" && rm -f "$out"*
    start=$(date +%s%N)
    mpirun --oversubscribe -n "$ranks" "$granwave" run "$input" "${quiet[@]}" "$@" \
      --out "$out" > /dev/null
    echo "mpirun -n $ranks: $((($(date +%s%N) - start) / 1000000)) ms"
    h5diff "$serial" "$out" /signals || { echo "/signals differ on $ranks ranks"; exit 1; }
    /usr/bin/python3 "$(dirname "$0")/compare_run_files.py" --checkpoint "$serial" "$out"
    ;;
  *)
    echo "rank_matrix.sh: unknown mode '$mode'" >&2
    exit 2
    ;;
esac
