#!/usr/bin/env bash
# One wave run under SLURM: sbatch jobscripts/slurm_wave_run.sh inputs/fcc_p_wave.toml
#SBATCH --job-name=granwave
#SBATCH --ntasks=1
#SBATCH --time=00:30:00
#SBATCH --output=granwave-%j.log
set -euo pipefail
input=${1:?usage: sbatch slurm_wave_run.sh INPUT.toml [extra granwave options]}
shift
repo=${SLURM_SUBMIT_DIR:-$(pwd)}
name=$(basename "$input" .toml)
out="results/${name}-${SLURM_JOB_ID:-local}.h5"
# The progress line goes to the job log; the run file is complete once "complete" = 1.
srun "$repo/build/bin/granwave" run "$input" --out "$out" "$@"
