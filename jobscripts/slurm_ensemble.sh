#!/usr/bin/env bash
# An ensemble of weakly polydisperse wave runs under SLURM:
#   sbatch --ntasks=32 jobscripts/slurm_ensemble.sh inputs/poly_p_wave_da2.toml 128 1
# arguments: INPUT.toml REALIZATIONS [RANKS_PER_REALIZATION=1] [extra granwave options]
# The tasks form groups of RANKS_PER_REALIZATION; each group runs its share of the seeds.
# Resubmitting the same command after a time-out resumes: realization files already in
# results/NAME-ensemble.h5.parts/ are skipped, and the final file is the same.
#SBATCH --job-name=granwave-ensemble
#SBATCH --ntasks=16
#SBATCH --time=02:00:00
#SBATCH --output=granwave-ensemble-%j.log
set -euo pipefail
input=${1:?usage: sbatch slurm_ensemble.sh INPUT.toml REALIZATIONS [RANKS_PER_REALIZATION]}
realizations=${2:?number of realizations}
per=${3:-1}
shift 2
[ $# -gt 0 ] && shift
repo=${SLURM_SUBMIT_DIR:-$(pwd)}
name=$(basename "$input" .toml)
mkdir -p results
# Not keyed by job id: a resubmission must find the realization files of the last job.
srun "$repo/build/bin/granwave" ensemble "$input" --realizations "$realizations" \
  --ranks-per-realization "$per" --out "results/${name}-ensemble.h5" "$@"
