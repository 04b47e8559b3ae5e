#!/usr/bin/env bash
# One small file of every kind for the Python tests (tests/python/test_*.py), made by the
# granwave binary under test: a run and an analysis of it, an ensemble, a mode study, a
# lattice, a packing, an eigen solve and a master-equation solution.
# usage: make_files.sh GRANWAVE SOURCE_DIR WORKDIR
set -euo pipefail
granwave=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$work"
short=(--set packing.layers=20 --set run.duration=1e-4)
"$granwave" run "$src/inputs/fcc_p_wave.toml" --set packing.layers=40 --set run.duration=4e-4 \
  --out run.h5 > run.log
cp run.h5 analysed.h5
"$granwave" analyze analysed.h5 --set 'analysis.fit_layers=[5, 30]' > analyze.log
"$granwave" ensemble "$src/inputs/poly_p_wave_da2.toml" --realizations 2 "${short[@]}" \
  --out ensemble.h5 > ensemble.log
"$granwave" modes "$src/inputs/standing_waves_poly.toml" --realizations 2 \
  --set packing.layers=20 --set run.duration=4e-5 --set output.interval=1e-6 \
  --set 'modes.sets=[[2], [3, 4]]' --out modes.h5 > modes.log
"$granwave" lattice "$src/inputs/fcc_p_wave.toml" --points 21 --out lattice.h5 > lattice.log
"$granwave" relax "$src/inputs/poly_p_wave_da2.toml" --set packing.layers=10 --out packing.h5 > relax.log
"$granwave" eigen "$src/inputs/eigen_fcc_regular.toml" --set packing.layers=6 --out eigen.h5 > eigen.log
"$granwave" master-equation --modes 5 --out master_equation.h5 > master_equation.log
echo "make_files: $(ls "$work"/*.h5 | wc -l) files in $work"
