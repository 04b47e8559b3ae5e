#!/usr/bin/env bash
# One wave run under SLURM: sbatch jobscripts/slurm_wave_run.sh inputs/fcc_p_wave.toml
# The bar is split along z over the tasks (one z-slab per rank; results are the same bits
# on any number of ranks). With output.checkpoint_every set, a job killed at its time
# limit continues with: sbatch jobscripts/slurm_wave_run.sh INPUT.toml --resume --out FILE
#SBATCH --job-name=granwave
#SBATCH --ntasks=4
#SBATCH --time=00:30:00
#SBATCH --output=granwave-%j.log
set -euo pipefail
input=${1:?usage: sbatch slurm_wave_run.sh INPUT.toml [extra granwave options]}
shift
repo=${SLURM_SUBMIT_DIR:-$(pwd)}
name=$(basename "$input" .toml)
out="results/${name}-${SLURM_JOB_ID:-local}.h5"
mkdir -p results
# The progress line goes to the job log; the run file is complete once "complete" = 1.
# A later --out in "$@" (for --resume) overrides this one.
srun "$repo/build/bin/granwave" run "$input" --out "$out" "$@"
