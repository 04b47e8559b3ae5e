#!/usr/bin/env bash
# Output safety under mpirun (issue 15): the claim on the output is taken by rank 0 and its
# outcome broadcast, so every rank of a refused job stops alike (no hang).
#  1. A run on 2 ranks writes w.h5; a second run on 3 ranks to the same --out is refused
#     (exit 2) while the first goes on, and the first's file ends complete and readable.
#     The refusal names the first run's pid, which proves the two overlapped; the first run
#     is long (about 10 s here) so that it still holds the claim when the second starts on a
#     fast or a loaded machine alike.
#  2. --out naming the input (through a symbolic link) on 3 ranks: exit 2, input unchanged.
#  3. A rerun on 2 ranks killed while it writes leaves the complete w.h5 byte for byte.
# Usage: output_safety_ranks.sh GRANWAVE INPUT WORKDIR
set -euo pipefail
granwave=$1 input=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$work"
cp "$input" in.toml
common=(--set packing.layers=60 --set output.progress=false)
mpirun --oversubscribe -n 2 "$granwave" run in.toml "${common[@]}" --set run.duration=1.6e-2 \
  --out w.h5 > first.out 2>&1 &
first=$!
for _ in $(seq 600); do [ -s w.h5.partial ] && break; sleep 0.1; done
status=0
mpirun --oversubscribe -n 3 "$granwave" run in.toml "${common[@]}" --set run.duration=2e-4 \
  --out w.h5 > second.out 2>&1 || status=$?
if [ "$status" -ne 2 ] || ! grep -q "output refused: w.h5 is being written by pid" second.out; then
  echo "case 1: the second run was not refused (exit $status):"; cat second.out; exit 1
fi
wait "$first" || { echo "case 1: the first run failed:"; cat first.out; exit 1; }
/usr/bin/python3 - w.h5 << 'PY'
import sys
import h5py
with h5py.File(sys.argv[1], "r") as f:
    sys.exit(0 if int(f.attrs["complete"]) == 1 and f["signals/time"].shape[0] > 1 else 1)
PY
[ ! -e w.h5.partial ] && [ ! -e w.h5.lock ] || { echo "case 1: staging files left"; exit 1; }

ln -s in.toml link.toml
cp in.toml in.before
status=0
mpirun --oversubscribe -n 3 "$granwave" run in.toml --out link.toml > same.out 2>&1 || status=$?
if [ "$status" -ne 2 ] || ! grep -q "output refused: --out link.toml is the input" same.out; then
  echo "case 2: --out naming the input was not refused (exit $status):"; cat same.out; exit 1
fi
cmp in.toml in.before

cp w.h5 w.before
mpirun --oversubscribe -n 2 "$granwave" run in.toml "${common[@]}" --set run.duration=2e-2 \
  --out w.h5 > rerun.out 2>&1 &
rerun=$!
for _ in $(seq 600); do [ -s w.h5.partial ] && break; sleep 0.1; done
sleep 1
for rank in $(pgrep -P "$rerun"); do kill -9 "$rank" 2> /dev/null || true; done
wait "$rerun" || true
cmp w.h5 w.before || { echo "case 3: the killed rerun changed w.h5"; exit 1; }
echo "output safety under mpirun: all three cases hold"
