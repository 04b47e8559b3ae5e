#!/usr/bin/env bash
# The run file of `granwave run` under mpirun -n RANKS equals the one-process file, bit for
# bit, in /signals and /packing. Usage: run_file_ranks.sh GRANWAVE INPUT RANKS WORKDIR
set -euo pipefail
granwave=$1 input=$2 ranks=$3 work=$4
mkdir -p "$work"
common=(--set packing.layers=48 --set run.duration=1e-4 --set output.progress=false)
"$granwave" run "$input" "${common[@]}" --out "$work/serial.h5" > /dev/null
mpirun --oversubscribe -n "$ranks" "$granwave" run "$input" "${common[@]}" \
  --out "$work/ranks$ranks.h5" > /dev/null
/usr/bin/python3 "$(dirname "$0")/compare_run_files.py" "$work/serial.h5" "$work/ranks$ranks.h5"
