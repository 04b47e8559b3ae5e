#!/usr/bin/env bash
# The damping study of thesis Fig. 4.3 (docs/analysis.md, "Damping study"): the reference
# P wave (inputs/fcc_p_wave_damped.toml) for contact.gamma_n from 0 to 1 kg/s, each run
# analysed, then the first-peak amplitudes against gamma_n in OUT_DIR/damping_study.png.
# Usage: bash scripts/damping-study.sh [OUT_DIR [BUILD_DIR]]   (about 1 minute)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/damping_study}
granwave=${2:-build}/bin/granwave
mkdir -p "$out"
files=()
for gamma in 0 0.01 0.02 0.03 0.05 0.07 0.1 0.14 0.2 0.3 0.5 0.7 1.0; do
  file="$out/gamma_$gamma.h5"
  "$granwave" run inputs/fcc_p_wave_damped.toml --out "$file" --set output.progress=false \
    --set contact.gamma_n="$gamma" >/dev/null
  "$granwave" analyze "$file" >/dev/null
  files+=("$file")
done
/usr/bin/python3 drivers/granwave-plot --damping-study "${files[@]}" --out "$out"
