#!/usr/bin/env bash
# The eigen-against-transient comparison of docs/validation.md ("Eigenmodes against
# transient runs"): for the regular and the Da = 2 delta 4x4x200 periodic bar, one packing
# file that both `granwave eigen` (all 9600 modes) and a transient run load, the Bloch
# branches along z, then scripts/eigen_compare.py with its figures in docs/figures/eigen/.
# LAYERS (default 200, the thesis's bar) sets the length: all modes cost about 10 min of
# CPU per 200-layer bar, under 2 min at 100 layers, 30 s at 50. Jobs run at nice 10, one at a time.
# usage: scripts/eigen_compare_runs.sh [BUILD_DIR] [LAYERS]   (from the source tree's root)
set -euo pipefail
bin=${1:-build}/bin/granwave
layers=${2:-200}
out=results/eigen_compare_$layers
figures=docs/figures/eigen/compare_$layers
mkdir -p "$out"
run() { nice -n 10 "$bin" "$@" --set "packing.layers=$layers"; }
# The polydisperse packing at rest by the force residual too (FIRE), so that the transient
# run is not swamped by residual motion (docs/input-reference.md, [relax]).
run relax inputs/eigen_fcc_regular.toml --out "$out/pk_regular.h5"
run relax inputs/eigen_fcc_poly.toml --set relax.method=fire --set relax.force_residual=1e-7 \
  --out "$out/pk_poly.h5"
nice -n 10 "$bin" lattice inputs/eigen_fcc_regular.toml --points 201 --out "$out/lattice.h5"
for bar in regular poly; do
  loaded=(--set packing.type=file --set "packing.path=$out/pk_$bar.h5")
  run run inputs/fcc_p_wave.toml "${loaded[@]}" --set 'source.velocity=[0.01,0.0,0.01]' \
    --set run.duration=2e-3 --set output.interval=5e-6 --set output.progress=false \
    --out "$out/run_$bar.h5"
  run eigen "inputs/eigen_fcc_$bar.toml" "${loaded[@]}" --set relax.enabled=false \
    --out "$out/eigen_$bar.h5" --json
done
for bar in regular poly; do
  /usr/bin/python3 scripts/eigen_compare.py "$out/eigen_$bar.h5" "$out/run_$bar.h5" \
    --lattice "$out/lattice.h5" --reference "$out/eigen_regular.h5" \
    --figures "$figures/$bar" | tee "$out/compare_$bar.txt"
  /usr/bin/python3 scripts/eigen_compare.py "$out/eigen_$bar.h5" "$out/run_$bar.h5" \
    --lattice "$out/lattice.h5" --reference "$out/eigen_regular.h5" --json \
    > "$out/compare_$bar.json"
done
