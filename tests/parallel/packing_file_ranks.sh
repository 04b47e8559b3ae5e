#!/usr/bin/env bash
# A frictional polydisperse packing relaxed on 2 ranks and saved equals the one relaxed in
# one process (bitwise, contact history included), and a run from the saved file under
# mpirun -n 2, 3 and 4 (each rank reading only its slab's rows) equals the one-process run
# from it, in /signals and /packing; so does such a run written on 2 ranks and resumed on 3.
# usage: packing_file_ranks.sh GRANWAVE INPUT.toml WORKDIR
set -euo pipefail
granwave=$1 input=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
common=(--set packing.layers=12 --set output.progress=false)
"$granwave" relax "$input" "${common[@]}" --out "$work/serial_packing.h5" > /dev/null
mpirun -n 2 --oversubscribe "$granwave" relax "$input" "${common[@]}" \
  --out "$work/ranks_packing.h5" > /dev/null
h5diff "$work/serial_packing.h5" "$work/ranks_packing.h5" /packing ||
  { echo "packing relaxed on 2 ranks differs"; exit 1; }
load=(--set packing.type=file --set "packing.path=\"$work/serial_packing.h5\""
  --set relax.enabled=false --set run.duration=1e-4)
"$granwave" run "$input" "${common[@]}" "${load[@]}" --out "$work/serial.h5" > /dev/null
for ranks in 2 3 4; do
  mpirun -n "$ranks" --oversubscribe "$granwave" run "$input" "${common[@]}" "${load[@]}" \
    --out "$work/ranks_$ranks.h5" > /dev/null
  echo "read on $ranks ranks:"
  /usr/bin/python3 "$(dirname "$0")/compare_run_files.py" "$work/serial.h5" "$work/ranks_$ranks.h5"
done
pieces=(--set output.checkpoint_every=7 --set output.snapshot_every=5)
"$granwave" run "$input" "${common[@]}" "${load[@]}" "${pieces[@]}" --set run.duration=2e-4 \
  --out "$work/whole.h5" > /dev/null
mpirun -n 2 --oversubscribe "$granwave" run "$input" "${common[@]}" "${load[@]}" "${pieces[@]}" \
  --set run.duration=1.1e-4 --out "$work/pieces.h5" > /dev/null
mpirun -n 3 --oversubscribe "$granwave" run "$input" "${common[@]}" "${load[@]}" "${pieces[@]}" \
  --set run.duration=2e-4 --out "$work/pieces.h5" --resume > /dev/null
echo "written on 2 ranks, resumed on 3:"
/usr/bin/python3 "$(dirname "$0")/compare_run_files.py" "$work/whole.h5" "$work/pieces.h5"
