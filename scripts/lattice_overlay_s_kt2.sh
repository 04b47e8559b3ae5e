#!/usr/bin/env bash
# Thesis Fig. 4.7 for docs/validation.md: the S wave at k_t/k_n = 2 (inputs/fcc_s_wave.toml,
# contact.kt = 2e5, mu = 0.5; 200 layers, 1.5 ms), its 2D-FFT dispersion images of v_x and
# w_y (`granwave analyze`, layers 30..-11: away from a mode of the source wall at 87.9 kHz,
# in the gap between S and R_s) under the Bloch branches (`granwave lattice`),
# and the first-lobe numbers of scripts/s_lobe_group_velocity.py. One DEM run of about a
# minute; a complete run file already in WORK_DIR is reused.
#   scripts/lattice_overlay_s_kt2.sh [BUILD_DIR] [WORK_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
work="${2:-$root/results/lattice_overlays}"
granwave="$build/bin/granwave"
figures="$root/docs/figures"
mkdir -p "$work" "$figures"
set_kt=(--set contact.kt=2e5 --set contact.mu_s=0.5 --set contact.mu_d=0.5)

"$granwave" lattice "$root/inputs/fcc_s_wave.toml" "${set_kt[@]}" --points 2001 \
  --out "$work/lattice_kt2.h5" > /dev/null
run="$work/s_kt2.h5"
if ! /usr/bin/python3 -c "import h5py,sys; sys.exit(int(h5py.File('$run','r').attrs['complete']) != 1)" 2>/dev/null; then
  "$granwave" run "$root/inputs/fcc_s_wave.toml" "${set_kt[@]}" --set output.progress=false \
    --out "$run" > /dev/null
fi
analysed() {  # field -> the analysis file, now holding that field's analysis
  "$granwave" analyze "$run" --field "$1" --set analysis.window=1.5e-3 \
    --set 'analysis.dispersion_layers=[30,-11]' > /dev/null
  echo "${run%.h5}.analysis.h5"
}
/usr/bin/python3 "$root/scripts/plot_lattice_overlay.py" "$work/lattice_kt2.h5" \
  "$figures/lattice_overlay_s_kt2.png" "S wave, k_t/k_n = 2 (thesis Fig. 4.7)" \
  "$(analysed v_x):v_x" "$(analysed w_y):w_y"
/usr/bin/python3 "$root/scripts/s_lobe_group_velocity.py" "$work/lattice_kt2.h5" "$run" v_x
echo "lattice_overlay_s_kt2: figure in $figures/lattice_overlay_s_kt2.png"
