#!/usr/bin/env bash
# Figures of docs/standing-waves.md, "Master equation" (thesis Figs. 5.18 and 5.19): the
# linear master equation with b^i_j = c_hat kappa_i kappa_j, B = 100, c_hat = 3.4e4 s^-2,
# for the mono-chromatic starts kappa = 2, 10, 20, 75 and the bi-chromatic 8 & 10, 10 & 15.
# A few seconds in all.
#   scripts/master_equation_figures.sh [BUILD_DIR] [WORK_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
work="${2:-$root/results/master_equation}"
granwave="$build/bin/granwave"
figures="$root/docs/figures/master_equation"
mkdir -p "$work" "$figures"

solve() {  # modes -> work/me_<modes>.h5, and its JSON summary next to it
  local modes="$1" tag="${1//,/_}"
  "$granwave" master-equation --bands 100 --c-hat 3.4e4 --modes "$modes" --t-max 1.5e-4 \
    --samples 301 --out "$work/me_$tag.h5" --json > "$work/me_$tag.json"
  echo "$work/me_$tag.h5"
}

mono=()
for m in 2 10 20 75; do mono+=("$(solve "$m")"); done
bi=()
for m in 8,10 10,15; do bi+=("$(solve "$m")"); done

/usr/bin/python3 "$root/scripts/plot_master_equation.py" "${mono[@]}" \
  --out "$figures/mono.png"
/usr/bin/python3 "$root/scripts/plot_master_equation.py" "${bi[@]}" \
  --out "$figures/bichromatic.png"
# The time at which the inserted modes keep half the energy, for the table of the page.
/usr/bin/python3 - "$work" <<'PY'
import json, sys, pathlib
for path in sorted(pathlib.Path(sys.argv[1]).glob("me_*.json")):
    s = json.loads(path.read_text())
    print(f"modes {','.join(map(str, s['modes'])):>6}: half of the energy left the inserted "
          f"modes at t = {s['half_time'] * 1e6:.1f} us; max |sum q - 1| = {s['energy_error']:.1e}")
PY
