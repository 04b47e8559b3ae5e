#!/usr/bin/env bash
# The same ensemble on 1 process, on 2 ranks as two groups of 1, and on 2 ranks as one
# group of 2 must give bitwise the same averages and summaries (h5diff without tolerance).
# usage: ensemble_ranks.sh GRANWAVE INPUT.toml WORKDIR
set -euo pipefail
granwave=$1 input=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
common=(--realizations 3 --set packing.layers=20 --set run.duration=2e-4)
"$granwave" ensemble "$input" "${common[@]}" --out "$work/serial.h5" > /dev/null
mpirun -n 2 --oversubscribe "$granwave" ensemble "$input" "${common[@]}" \
  --ranks-per-realization 1 --out "$work/g1.h5" > /dev/null
mpirun -n 2 --oversubscribe "$granwave" ensemble "$input" "${common[@]}" \
  --ranks-per-realization 2 --out "$work/g2.h5" > /dev/null
for f in g1 g2; do
  h5diff "$work/serial.h5" "$work/$f.h5" /ensemble || { echo "ensemble differs: $f"; exit 1; }
done
echo "ensemble_ranks: identical for 1 process, g = 1 and g = 2"
