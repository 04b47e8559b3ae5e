#!/usr/bin/env bash
# The default job on a fresh machine: install, build, run the reference P wave
# (inputs/fcc_p_wave.toml), analyse it (docs/analysis.md) and plot it. Output:
# results/fcc_p_wave.h5, figures in results/fcc_p_wave/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/bin/granwave run inputs/fcc_p_wave.toml --out results/fcc_p_wave.h5
build/bin/granwave analyze results/fcc_p_wave.h5
/usr/bin/python3 drivers/granwave-plot results/fcc_p_wave.h5 --out results/fcc_p_wave
echo "run file: results/fcc_p_wave.h5   figures: results/fcc_p_wave/"
