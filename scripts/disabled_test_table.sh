#!/usr/bin/env bash
# Runs one disabled table test of test_physics and keeps the lines it marks with TAG as a
# CSV: the tables of docs/validation.md that come from in-process DEM runs
# (scripts/lattice_speed_table.sh, scripts/along_x_speed_table.sh).
#   scripts/disabled_test_table.sh BUILD_DIR GTEST_FILTER TAG CSV
set -euo pipefail
build="$1" filter="$2" tag="$3" csv="$4"
cmake --build "$build" -j2 --target test_physics
mkdir -p "$(dirname "$csv")"
log="$csv.log"
"$build/bin/test_physics" --gtest_also_run_disabled_tests --gtest_filter="$filter" | tee "$log"
grep "^$tag: " "$log" | sed "s/^$tag: //; s/ /,/g" > "$csv"
rm "$log"
