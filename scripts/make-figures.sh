#!/usr/bin/env bash
# Regenerates the figures and numbers of docs/analysis.md and docs/validation.md
# ("Wave analysis"): the reference P and S runs, the damped P run
# (inputs/fcc_p_wave_damped.toml, gamma_n = 0.1 kg/s) and the damping study
# (scripts/damping-study.sh, gamma_n from 0 to 1 kg/s), each analysed with `granwave analyze`.
# Run files go to results/analysis/, figures to docs/figures/. About 2 minutes on 2 cores.
# Usage: bash scripts/make-figures.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
granwave="$build/bin/granwave"
plot="/usr/bin/python3 drivers/granwave-plot"
runs=results/analysis
figures=docs/figures
mkdir -p "$runs" "$figures"

run_and_analyze() {  # NAME INPUT [--set ...]
  local name=$1 input=$2
  shift 2
  "$granwave" run "$input" --out "$runs/$name.h5" --set output.progress=false "$@" >/dev/null
  "$granwave" analyze "$runs/$name.h5" --json >"$runs/$name.json"
  "$granwave" analyze "$runs/$name.h5"
}

run_and_analyze p_wave inputs/fcc_p_wave.toml
run_and_analyze s_wave inputs/fcc_s_wave.toml
run_and_analyze p_wave_damped inputs/fcc_p_wave_damped.toml
$plot "$runs/p_wave.h5" --out "$figures/p_wave"
$plot "$runs/s_wave.h5" --out "$figures/s_wave"
$plot "$runs/p_wave_damped.h5" --out "$figures/p_wave_damped"

# Damping study (thesis Fig. 4.3): the same P run for gamma_n from 0 to 1 kg/s.
bash scripts/damping-study.sh "$runs/damping_study" "$build"
cp "$runs/damping_study/damping_study.png" "$figures/"
echo "figures in $figures/, run files and JSON in $runs/"
