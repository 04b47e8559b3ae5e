#!/usr/bin/env bash
# The standing-wave results of docs/standing-waves.md and docs/validation.md ("Standing
# waves"): the thesis protocol on 8 polydisperse packings and on the regular bar, the
# same packings at a tenth of the amplitude (a few sets), packings relaxed less deeply (as
# the thesis), and rate-only runs that test how the early-time rates depend on amplitude,
# relaxation and the phase of the sine; then the figures and tables, and the master
# equation against the simulations. About 25 minutes on one core. Rerunning resumes
# every job.
# usage: scripts/standing_waves.sh [RESULTS=results] [FIGURES=docs/figures/standing_waves]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
granwave=${GRANWAVE:-$repo/build/bin/granwave}
results=${1:-$repo/results}
figures=${2:-$repo/docs/figures/standing_waves}
poly=$repo/inputs/standing_waves_poly.toml
regular=$repo/inputs/standing_waves_regular.toml
mkdir -p "$results"
run() { echo "+ granwave modes $*" >&2; "$granwave" modes "$@"; }

# The protocol: 15 mono-chromatic sets and 8 + 10, 4 ms, amplitude 0.01 m/s.
run "$poly" --realizations 8 --out "$results/standing_waves_poly.h5" \
  | tee "$results/standing_waves_poly.txt"
run "$regular" --realizations 1 --out "$results/standing_waves_regular.h5" \
  | tee "$results/standing_waves_regular.txt"
# The same packings at 0.001 m/s: which features need contacts that open.
small=(--set source.amplitude=0.001 --set 'modes.sets=[[8], [10], [20], [75], [8, 10]]')
run "$poly" --realizations 8 "${small[@]}" --out "$results/standing_waves_poly_a001.h5" \
  | tee "$results/standing_waves_poly_a001.txt"
run "$regular" --realizations 1 "${small[@]}" --out "$results/standing_waves_regular_a001.h5" \
  > /dev/null
# Packings relaxed to the thesis's 1e-7 only: with kappa = 20 and 75 inserted, and with
# nothing inserted (amplitude 0), to show the residual motion they keep.
loose=(--set relax.ekin_epot_ratio=1e-7 --set 'modes.sets=[[20], [75], [8], [10], [8, 10]]')
run "$poly" --realizations 8 "${loose[@]}" --out "$results/standing_waves_poly_1e7.h5" \
  | tee "$results/standing_waves_poly_1e7.txt"
run "$poly" --realizations 8 --set relax.ekin_epot_ratio=1e-7 --set source.amplitude=0 \
  --set 'modes.sets=[[20]]' --out "$results/standing_waves_poly_1e7_rest.h5" > /dev/null
# Early-time rates only (the 100 early steps): at 0.001 m/s, from packings relaxed to 1e-7,
# and with the sine on the lattice heights (no leakage into other bands at t = 0).
rates=(--set run.duration=2e-5
       --set 'modes.sets=[[1], [2], [4], [5], [8], [10], [15], [20], [25], [33], [40], [50], [60], [75], [100]]')
run "$poly" --realizations 8 "${rates[@]}" --set source.amplitude=0.001 \
  --out "$results/standing_waves_rates_a0.001.h5" | tee "$results/standing_waves_rates_a0.001.txt"
run "$poly" --realizations 8 "${rates[@]}" --set relax.ekin_epot_ratio=1e-7 \
  --out "$results/standing_waves_rates_1e7.h5" | tee "$results/standing_waves_rates_1e7.txt"
run "$poly" --realizations 8 "${rates[@]}" --set source.standing_wave_z=\"lattice\" \
  --out "$results/standing_waves_rates_lattice_z.h5" | tee "$results/standing_waves_rates_lattice_z.txt"

/usr/bin/python3 "$repo/scripts/plot_standing_waves.py" --poly "$results/standing_waves_poly.h5" \
  --regular "$results/standing_waves_regular.h5" --out "$figures" --table \
  --small "$results/standing_waves_poly_a001.h5" --small-regular "$results/standing_waves_regular_a001.h5" \
  --loose "$results/standing_waves_poly_1e7.h5" --rest "$results/standing_waves_poly_1e7_rest.h5" \
  --sensitivity "$results/standing_waves_rates_a0.001.h5" "$results/standing_waves_rates_1e7.h5" \
  "$results/standing_waves_rates_lattice_z.h5"
bash "$repo/scripts/standing_waves_vs_master_equation.sh" "$results/standing_waves_poly.h5" \
  "$results/standing_waves_me" "$figures"
