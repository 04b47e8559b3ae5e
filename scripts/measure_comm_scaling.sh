#!/usr/bin/env bash
# The per-rank costs of the scaling model in docs/performance.md ("Scaling from measured
# per-rank costs"): short `granwave run`s on 1, 8 and 16 ranks (oversubscribed: message
# counts and sizes do not depend on the cores, times do), whose /perf/communication gives
# the messages and bytes per step and per rebuild, and one-rank runs whose /perf/timing
# gives the compute per particle and step. Then scripts/comm_scaling_model.py prints the
# measured table and the model for 1000 ranks and 1e9 particles.
#   bash scripts/measure_comm_scaling.sh [BUILD_DIR] [WORK_DIR] [model options]...
# defaults: build, a temporary directory (kept when given). About 3 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
work=${2:-}
shift $(($# < 2 ? $# : 2))
if [ -z "$work" ]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
granwave=$build/bin/granwave
run() {  # run NAME RANKS INPUT [--set ...]...
  local name=$1 ranks=$2 input=$3
  shift 3
  mpirun --oversubscribe -n "$ranks" "$granwave" run "$input" --out "$work/$name.h5" \
    --set output.progress=false --quiet "$@" > /dev/null
}
# The dense bar (frictional S wave, rebuilds rare): 4x4 layers of 16 particles, 100 layers
# per rank (weak) and 1600 layers on every rank count (strong); 8x8 for the halo's growth
# with the cross-section. 600 steps, a sample every 5 as shipped.
dense=(--set run.duration=1.2e-4)
for p in 1 8 16; do
  run "weak_4x4_p$p" "$p" inputs/fcc_s_wave_kt02.toml --set packing.layers=$((100 * p)) "${dense[@]}"
  run "strong_4x4_p$p" "$p" inputs/fcc_s_wave_kt02.toml --set packing.layers=1600 "${dense[@]}"
done
run weak_8x8_p8 8 inputs/fcc_s_wave_kt02.toml --set packing.nx=8 --set packing.ny=8 \
  --set packing.layers=800 "${dense[@]}"
run weak_8x8_p1 1 inputs/fcc_s_wave_kt02.toml --set packing.nx=8 --set packing.ny=8 \
  --set packing.layers=100 "${dense[@]}"
# The loose gas (rebuilds every few steps): 12 layers per rank, at half the shipped
# velocity spread (at 4 m/s the larger gases of 8 and 16 ranks draw pairs that the
# overlap monitor stops).
for p in 1 8 16; do
  run "gas_p$p" "$p" inputs/random_loose_gas.toml --set packing.layers=$((12 * p)) \
    --set packing.velocity_std=2.0
done
/usr/bin/python3 scripts/comm_scaling_model.py "$work" "$@"
