#!/usr/bin/env bash
# Coordination numbers of relaxed weakly polydisperse bars (docs/validation.md, "Weak
# polydispersity"): relaxes every input below for seeds 1..SEEDS with `granwave relax`
# and prints, per input, the mean, the sample standard deviation and the range of the
# coordination number, the relaxation steps and wall time, as a Markdown table. A seed
# whose relaxation ran out of relax.max_time is counted (and still averaged).
# usage: [INPUTS="poly_p_wave_da2 ..."] scripts/poly_coordination.sh [SEEDS=8] [--set ...]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
granwave=${GRANWAVE:-$repo/build/bin/granwave}
seeds=${1:-8}
shift || true
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
inputs=(${INPUTS:-poly_p_wave_da05 poly_p_wave_da1 poly_p_wave_da2 poly_p_wave_da2_kt02 poly_p_wave_da2_hertz})
echo "| input | seeds | not converged | C mean | C std | C min | C max | relax steps (mean) | wall s (mean) |"
echo "|---|---|---|---|---|---|---|---|---|"
for name in "${inputs[@]}"; do
  : > "$work/$name.txt"
  for seed in $(seq 1 "$seeds"); do
    "$granwave" relax "$repo/inputs/$name.toml" --out "$work/packing.h5" \
      --set packing.polydispersity.seed="$seed" "$@" > "$work/log.txt" || true
    # "granwave: relaxed (damped) converged after N steps (T s simulated, W s wall): ..."
    # "granwave: coordination number C (n contacts), E_pot = ..."
    steps=$(sed -n 's/.* after \([0-9]*\) steps.*/\1/p' "$work/log.txt")
    wall=$(sed -n 's/.* simulated, \([0-9.e+-]*\) s wall.*/\1/p' "$work/log.txt")
    c=$(sed -n 's/.*coordination number \([0-9.]*\) .*/\1/p' "$work/log.txt")
    failed=0
    grep -q "NOT converged" "$work/log.txt" && failed=1
    echo "$c $steps $wall $failed" >> "$work/$name.txt"
  done
  awk -v name="$name" '
    { c[NR] = $1; s += $1; steps += $2; wall += $3; failed += $4 }
    END {
      n = NR; m = s / n; v = 0; lo = c[1]; hi = c[1]
      for (i = 1; i <= n; ++i) { v += (c[i] - m)^2; if (c[i] < lo) lo = c[i]; if (c[i] > hi) hi = c[i] }
      sd = n > 1 ? sqrt(v / (n - 1)) : 0
      printf "| %s | %d | %d | %.3f | %.3f | %.3f | %.3f | %.0f | %.2f |\n", name, n, failed, m, sd, lo, hi, steps / n, wall / n
    }' "$work/$name.txt"
done
