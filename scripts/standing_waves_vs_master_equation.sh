#!/usr/bin/env bash
# The linear master equation (granwave master-equation) against the standing-wave
# simulations (granwave modes), one figure per case: mono-chromatic kappa = 2, 10, 20, 75
# and bi-chromatic 8 & 10 (docs/standing-waves.md, "Master equation against the
# simulations"). The rates are b^i_j = c_hat kappa_i kappa_j with the c_hat fitted to the
# simulations; the simulation's q is the scaled amplitude A~ of eq. 5.4, mean over packings.
# usage: scripts/standing_waves_vs_master_equation.sh [POLY.h5] [WORK_DIR] [FIGURES]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
granwave=${GRANWAVE:-$root/build/bin/granwave}
poly="${1:-$root/results/standing_waves_poly.h5}"
work="${2:-$root/results/standing_waves_me}"
figures="${3:-$root/docs/figures/standing_waves}"
mkdir -p "$work" "$figures"
t_max=3e-4
# c_hat of the simulations and the set holding each case, from the mode file.
read -r c_hat bands < <(/usr/bin/python3 - "$poly" <<'PY'
import h5py, sys
with h5py.File(sys.argv[1], "r") as f:
    m = f["modes"]
    print(m["linear_growth"].attrs["c_hat"], m.attrs["bands"])
PY
)
set_of() {  # label (e.g. 8+10) -> /modes/set_SS
  /usr/bin/python3 - "$poly" "$1" <<'PY'
import h5py, sys
with h5py.File(sys.argv[1], "r") as f:
    for name, g in f["modes"].items():
        if name.startswith("set_") and g.attrs["label"] == sys.argv[2]:
            print("/modes/" + name)
            break
    else:
        sys.exit("no set " + sys.argv[2] + " in " + sys.argv[1])
PY
}
field=$(/usr/bin/python3 -c "import h5py,sys; print(h5py.File(sys.argv[1],'r')['modes'].attrs['fields'].split(',')[0])" "$poly")
echo "c_hat = $c_hat s^-2, B = $bands"
for modes in 2 10 20 75 8,10; do
  tag=${modes//,/_}
  label=${modes//,/+}
  "$granwave" master-equation --bands "$bands" --c-hat "$c_hat" --modes "$modes" \
    --t-max "$t_max" --samples 601 --out "$work/me_$tag.h5" --json > "$work/me_$tag.json"
  set=$(set_of "$label")
  /usr/bin/python3 "$root/scripts/plot_master_equation.py" "$work/me_$tag.h5" \
    --overlay "$poly" --dataset "$set/$field/scaled" --time-dataset /modes/time \
    --t-max "$t_max" --out "$figures/master_equation_$tag.png" \
    --title "kappa_i = ${modes//,/ and }: master equation (c_hat = $(printf %.3g "$c_hat") s^-2) and A~ of the simulations"
  echo "wrote $figures/master_equation_$tag.png"
done
