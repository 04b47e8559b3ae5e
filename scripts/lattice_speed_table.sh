#!/usr/bin/env bash
# Wave speed against k_t/k_n for docs/validation.md (thesis Fig. 4.6): DEM first-lobe
# time of flight (layers 10..150), affine stiffness tensor and Bloch slope, for P and S.
# Runs 12 DEM runs in process (a few minutes); writes docs/figures/lattice_speeds.csv and
# docs/figures/lattice_speeds.png.
#   scripts/lattice_speed_table.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
cmake --build "$build" -j2 --target test_physics
out="$root/docs/figures"
mkdir -p "$out"
"$build/bin/test_physics" --gtest_also_run_disabled_tests \
  --gtest_filter='LatticeSpeeds.DISABLED_TableAgainstTangentialStiffness' | tee "$out/lattice_speeds.log"
grep '^speed-table: ' "$out/lattice_speeds.log" | sed 's/^speed-table: //; s/ /,/g' > "$out/lattice_speeds.csv"
rm "$out/lattice_speeds.log"
/usr/bin/python3 "$root/scripts/plot_lattice_speeds.py" "$out/lattice_speeds.csv" "$out/lattice_speeds.png"
