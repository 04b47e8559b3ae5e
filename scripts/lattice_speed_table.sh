#!/usr/bin/env bash
# Wave speed against k_t/k_n for docs/validation.md (thesis Fig. 4.6): DEM first-lobe
# time of flight (layers 10..150), affine stiffness tensor and Bloch slope, for P and S.
# Runs 12 DEM runs in process (a few minutes); writes docs/figures/lattice_speeds.csv and
# docs/figures/lattice_speeds.png.
#   scripts/lattice_speed_table.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
"$root/scripts/disabled_test_table.sh" "$build" 'LatticeSpeeds.DISABLED_TableAgainstTangentialStiffness' speed-table "$root/docs/figures/lattice_speeds.csv"
/usr/bin/python3 "$root/scripts/plot_lattice_speeds.py" "$root/docs/figures/lattice_speeds.csv" "$root/docs/figures/lattice_speeds.png"
