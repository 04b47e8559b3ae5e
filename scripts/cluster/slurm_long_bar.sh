#!/usr/bin/env bash
# A long bar on several nodes under Slurm, launched with srun, its run file on a parallel
# file system with collective-buffering hints (io_hints.sh):
#   sbatch scripts/cluster/slurm_long_bar.sh [INPUT.toml] [granwave options]...
# Defaults: inputs/fcc_p_wave.toml as a 4x4x200000 bar (3.2M particles), 512 slabs of
# about 390 layers, a checkpoint every 100 samples. Submit from the repository's top
# directory (granwave built in build/). The output goes to $GRANWAVE_OUTPUT_DIR, else
# $SCRATCH/granwave, else results/. A job stopped at its time limit continues with
#   sbatch scripts/cluster/slurm_long_bar.sh INPUT.toml --resume --out FILE
# (the same bits as one uninterrupted run, on any number of ranks).
#SBATCH --job-name=granwave-bar
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=128
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=granwave-bar-%j.log
set -euo pipefail
repo=${SLURM_SUBMIT_DIR:-$(pwd)}
input=${1:-$repo/inputs/fcc_p_wave.toml}
[ $# -gt 0 ] && shift
source "$repo/scripts/cluster/io_hints.sh"
granwave_output_dir "$repo"
name=$(basename "$input" .toml)
out="$out_dir/${name}-${SLURM_JOB_ID:-local}.h5"
# One rank per core, pinned: the step loop is compute-bound per slab, and each rank talks
# to its two z neighbours only (docs/performance.md, "Scaling from measured per-rank
# costs"). Slabs need more layers than the halo is wide: keep layers / ranks >= 10.
# A later --out in "$@" (for --resume) overrides this one.
layers=${GRANWAVE_LAYERS-200000}  # set GRANWAVE_LAYERS= to keep the input's
srun --cpu-bind=cores "$repo/build/bin/granwave" run "$input" \
  ${layers:+--set "packing.layers=$layers"} --set output.checkpoint_every=100 \
  --set output.progress=false --out "$out" "$@"
echo "run file: $out"
