#!/usr/bin/env bash
# Wave speeds along the crystal's x axis for docs/validation.md (thesis 4.1.2, anisotropy):
# the turned bar (inputs/fcc_p_wave_along_x.toml, packing.orientation = "x"), P and the two
# S polarisations (S_x: along the bar's x = the crystal's y; S_y: along the crystal's z) at
# k_t/k_n = 0 and 0.2: DEM first-lobe speed (layers 10..150), the stiffness tensor of the
# bar's contact network and the Bloch slope. Six DEM runs in process (a few minutes);
# writes docs/figures/along_x_speeds.csv.
#   scripts/along_x_speed_table.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
"$root/scripts/disabled_test_table.sh" "$build" 'AlongX.DISABLED_TableAlongX' along-x "$root/docs/figures/along_x_speeds.csv"
