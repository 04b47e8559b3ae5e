#!/usr/bin/env bash
# Overlay figures of docs/validation.md (thesis Fig. 3.6): full P, S and R runs (200
# layers, 1.5 ms) for k_t/k_n = 0.2 and 1, their 2D-FFT dispersion images
# (`granwave analyze`, layers 10..-11, the whole run) and the Bloch branches
# (`granwave lattice`). Six DEM runs of about a minute each on a loaded 2-core machine.
# Complete run files already in WORK_DIR are reused; --runs-only stops after the runs.
#   scripts/lattice_overlays.sh [--runs-only] [BUILD_DIR] [WORK_DIR]
set -euo pipefail
runs_only=0
if [ "${1:-}" = "--runs-only" ]; then
  runs_only=1
  shift
fi
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
work="${2:-$root/results/lattice_overlays}"
granwave="$build/bin/granwave"
figures="$root/docs/figures"
mkdir -p "$work" "$figures"

analysed() {  # run file, field -> its analysis file, now holding that field's analysis
  local run="$1" field="$2"
  "$granwave" analyze "$run" --field "$field" --set analysis.window=1.5e-3 \
    --set 'analysis.dispersion_layers=[10,-11]' > /dev/null
  echo "${run%.h5}.analysis.h5"
}

for ratio in 0.2 1; do
  tag="kt$(echo "$ratio" | tr -d .)"
  kt="$(awk "BEGIN{print $ratio * 1e5}")"
  "$granwave" lattice "$root/inputs/fcc_p_wave.toml" --set contact.kt="$kt" --out "$work/lattice_$tag.h5" > /dev/null
  for wave in p s r; do
    run="$work/${wave}_$tag.h5"
    # A complete run file from an earlier call is reused (delete WORK_DIR to redo them).
    if ! /usr/bin/python3 -c "import h5py,sys; sys.exit(int(h5py.File('$run','r').attrs['complete']) != 1)" 2>/dev/null; then
      "$granwave" run "$root/inputs/fcc_${wave}_wave.toml" --set contact.kt="$kt" \
        --set output.progress=false --out "$run" > /dev/null
    fi
  done
  [ "$runs_only" = 1 ] && continue
  /usr/bin/python3 "$root/scripts/plot_lattice_overlay.py" "$work/lattice_$tag.h5" \
    "$figures/lattice_overlay_p_$tag.png" "P wave, k_t/k_n = $ratio" \
    "$(analysed "$work/p_$tag.h5" v_z):v_z"
  /usr/bin/python3 "$root/scripts/plot_lattice_overlay.py" "$work/lattice_$tag.h5" \
    "$figures/lattice_overlay_s_$tag.png" "S wave, k_t/k_n = $ratio" \
    "$(analysed "$work/s_$tag.h5" v_x):v_x" "$(analysed "$work/s_$tag.h5" w_y):w_y"
  /usr/bin/python3 "$root/scripts/plot_lattice_overlay.py" "$work/lattice_$tag.h5" \
    "$figures/lattice_overlay_r_$tag.png" "R wave, k_t/k_n = $ratio" \
    "$(analysed "$work/r_$tag.h5" w_z):w_z"
done
[ "$runs_only" = 1 ] || echo "lattice_overlays: figures in $figures"
