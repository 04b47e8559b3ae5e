#!/usr/bin/env bash
# The run file of `granwave run` under mpirun -n RANKS equals the one-process file, bit for
# bit, in /signals, /packing, /snapshots and the final /checkpoint (datasets and attributes),
# although every rank writes its own rows of the packing, contacts, snapshots and
# checkpoint; and it is no larger than the one-process file (checkpoints replaced in place,
# not piled up). Its /perf/communication counts the halo messages of an open bar exactly.
# Usage: run_file_ranks.sh GRANWAVE INPUT RANKS WORKDIR
set -euo pipefail
granwave=$1 input=$2 ranks=$3 work=$4
mkdir -p "$work"
common=(--set packing.layers=48 --set run.duration=1e-4 --set output.progress=false
        --set output.checkpoint_every=10 --set output.snapshot_every=15)
"$granwave" run "$input" "${common[@]}" --out "$work/serial.h5" > /dev/null
mpirun --oversubscribe -n "$ranks" "$granwave" run "$input" "${common[@]}" \
  --out "$work/ranks$ranks.h5" > /dev/null
/usr/bin/python3 "$(dirname "$0")/compare_run_files.py" --checkpoint "$work/serial.h5" \
  "$work/ranks$ranks.h5"
checks="$(dirname "$0")/check_perf_communication.py"
/usr/bin/python3 "$checks" "$work/serial.h5" 1
/usr/bin/python3 "$checks" "$work/ranks$ranks.h5" "$ranks"
serial=$(stat -c %s "$work/serial.h5") parallel=$(stat -c %s "$work/ranks$ranks.h5")
echo "file sizes: 1 process $serial bytes, $ranks ranks $parallel bytes"
# Collective writes may align or place blocks differently; a pile of old checkpoints
# would double the file.
if [ "$parallel" -gt $((serial + serial / 10)) ]; then
  echo "the $ranks-rank file is more than 10 % larger than the one-process file" >&2
  exit 1
fi
