#!/usr/bin/env bash
# A run written on FIRST ranks and continued (--resume, longer run.duration) on SECOND ranks
# equals the uninterrupted one-process run, bit for bit, in /signals, /packing and
# /snapshots: the collective writes and the root-only phases between them (snapshots every
# 5 samples, checkpoints every 7) leave the file as one process would.
# Usage: resume_ranks.sh GRANWAVE INPUT FIRST SECOND WORKDIR
set -euo pipefail
granwave=$1 input=$2 first=$3 second=$4 work=$5
mkdir -p "$work"
rm -f "$work"/whole.h5* "$work"/pieces.h5*
common=(--set packing.layers=40 --set output.checkpoint_every=7 --set output.snapshot_every=5
        --set output.progress=false)
launch() {
  if [ "$1" -eq 1 ]; then shift; "$@"; else local n=$1; shift; mpirun --oversubscribe -n "$n" "$@"; fi
}
"$granwave" run "$input" "${common[@]}" --set run.duration=2e-4 --out "$work/whole.h5" > /dev/null
launch "$first" "$granwave" run "$input" "${common[@]}" --set run.duration=1.1e-4 \
  --out "$work/pieces.h5" > /dev/null
launch "$second" "$granwave" run "$input" "${common[@]}" --set run.duration=2e-4 \
  --out "$work/pieces.h5" --resume > /dev/null
/usr/bin/python3 "$(dirname "$0")/compare_run_files.py" "$work/whole.h5" "$work/pieces.h5"
