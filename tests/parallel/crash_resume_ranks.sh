#!/usr/bin/env bash
# A run on 2 ranks killed (SIGKILL, every rank) past 40 % of its steps leaves a readable run
# file with complete = 0 under its staging name (crashed.h5.partial) and nothing at
# crashed.h5; resumed on 3 ranks from its last checkpoint it equals the uninterrupted
# one-process run, bit for bit, in /signals, /packing and /snapshots.
# Usage: crash_resume_ranks.sh GRANWAVE INPUT WORKDIR
set -euo pipefail
granwave=$1 input=$2 work=$3
mkdir -p "$work"
rm -f "$work"/whole.h5* "$work"/crashed.h5* "$work"/progress.log
common=(--set packing.layers=200 --set output.checkpoint_every=40 --set output.snapshot_every=100
        --set run.duration=3e-3)
"$granwave" run "$input" "${common[@]}" --set output.progress=false --out "$work/whole.h5" \
  > /dev/null
mpirun --oversubscribe -n 2 "$granwave" run "$input" "${common[@]}" --set output.progress=true \
  --out "$work/crashed.h5" > "$work/progress.log" 2>&1 &
launcher=$!
killed=0
while kill -0 "$launcher" 2> /dev/null; do
  if grep -qE '\( *([4-8][0-9]|9[0-5])\.[0-9]%\)' "$work/progress.log"; then
    for rank in $(pgrep -P "$launcher"); do kill -9 "$rank" 2> /dev/null || true; done
    killed=1
    break
  fi
  sleep 0.1
done
wait "$launcher" || true
if [ "$killed" -ne 1 ]; then
  echo "the run ended before it could be killed between 40 and 95 %"
  exit 1
fi
if [ -e "$work/crashed.h5" ]; then
  echo "the killed run left a file at crashed.h5, not only crashed.h5.partial"
  exit 1
fi
/usr/bin/python3 - "$work/crashed.h5.partial" << 'PY'
import sys
import h5py
with h5py.File(sys.argv[1], "r") as f:
    complete, samples = int(f.attrs["complete"]), f["signals/time"].shape[0]
    print(f"killed: complete = {complete}, {samples} samples, checkpoint: {'checkpoint' in f}")
    sys.exit(0 if complete == 0 and "checkpoint" in f else 1)
PY
mpirun --oversubscribe -n 3 "$granwave" run "$input" "${common[@]}" --set output.progress=false \
  --out "$work/crashed.h5" --resume > /dev/null
/usr/bin/python3 "$(dirname "$0")/compare_run_files.py" "$work/whole.h5" "$work/crashed.h5"
