#!/usr/bin/env bash
# Relaxation cost for Da = 2 delta (docs/performance.md, "Relaxation"): damped dynamics
# (the input's gamma_b = 0.1, and the interface default 0.5) against FIRE, seeds 1..SEEDS
# of the 4x4x200 bar, one process each. Prints one Markdown row per method and seed:
# steps, wall and CPU seconds, final E_kin/E_pot, coordination number, E_pot.
# usage: scripts/relax_cost.sh [SEEDS=3]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
granwave=${GRANWAVE:-$repo/build/bin/granwave}
seeds=${1:-3}
shift || true
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "| method | seed | steps | wall s | CPU s | E_kin/E_pot | C | E_pot [J] |"
echo "|---|---|---|---|---|---|---|---|"
for seed in $(seq 1 "$seeds"); do
  for method in "damped gamma_b=0.1" "damped gamma_b=0.5" "fire"; do
    set -- $method
    extra=(--set relax.method="$1")
    [ $# -gt 1 ] && extra+=(--set "relax.$2")
    /usr/bin/time -f "%U %S" -o "$work/time.txt" "$granwave" relax \
      "$repo/inputs/poly_p_wave_da2.toml" --out "$work/p.h5" \
      --set packing.polydispersity.seed="$seed" "${extra[@]}" > "$work/log.txt" || true
    steps=$(sed -n 's/.* after \([0-9]*\) steps.*/\1/p' "$work/log.txt")
    wall=$(sed -n 's/.* simulated, \([0-9.e+-]*\) s wall.*/\1/p' "$work/log.txt")
    ratio=$(sed -n 's/.*E_kin\/E_pot = \([0-9.e+-]*\).*/\1/p' "$work/log.txt")
    c=$(sed -n 's/.*coordination number \([0-9.]*\) .*/\1/p' "$work/log.txt")
    epot=$(sed -n 's/.*E_pot = \([0-9.e+-]*\) J.*/\1/p' "$work/log.txt")
    cpu=$(awk '{printf "%.2f", $1 + $2}' "$work/time.txt")
    echo "| $method | $seed | $steps | $wall | $cpu | $ratio | $c | $epot |"
  done
done
