#!/usr/bin/env bash
# The same `granwave modes` job on 1 process, on 2 ranks as two groups of 1 and on 2 ranks
# as one group of 2 must give bitwise the same /modes (h5diff without tolerance).
# usage: modes_ranks.sh GRANWAVE INPUT.toml WORKDIR
set -euo pipefail
granwave=$1 input=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
common=(--realizations 3 --set packing.layers=20 --set run.duration=8e-5
        --set output.interval=1e-6 --set 'modes.sets=[[2], [5], [3, 4]]')
"$granwave" modes "$input" "${common[@]}" --out "$work/serial.h5" > /dev/null
mpirun -n 2 --oversubscribe "$granwave" modes "$input" "${common[@]}" \
  --ranks-per-realization 1 --out "$work/g1.h5" > /dev/null
mpirun -n 2 --oversubscribe "$granwave" modes "$input" "${common[@]}" \
  --ranks-per-realization 2 --out "$work/g2.h5" > /dev/null
for f in g1 g2; do
  h5diff "$work/serial.h5" "$work/$f.h5" /modes || { echo "modes differ: $f"; exit 1; }
done
echo "modes_ranks: identical for 1 process, g = 1 and g = 2"
