#!/usr/bin/env bash
# The standing-wave protocol (`granwave modes`, docs/standing-waves.md) under SLURM:
#   sbatch --ntasks=8 jobscripts/slurm_modes.sh inputs/standing_waves_poly.toml 64 1
# arguments: INPUT.toml REALIZATIONS [RANKS_PER_REALIZATION=1] [extra granwave options]
# As slurm_ensemble.sh: groups of RANKS_PER_REALIZATION tasks share out the packings, and
# resubmitting the same command resumes from results/NAME-modes.h5.parts/.
#SBATCH --job-name=granwave-modes
#SBATCH --ntasks=8
#SBATCH --time=02:00:00
#SBATCH --output=granwave-modes-%j.log
set -euo pipefail
input=${1:?usage: sbatch slurm_modes.sh INPUT.toml REALIZATIONS [RANKS_PER_REALIZATION]}
realizations=${2:?number of realizations}
per=${3:-1}
shift 2
[ $# -gt 0 ] && shift
repo=${SLURM_SUBMIT_DIR:-$(pwd)}
name=$(basename "$input" .toml)
mkdir -p results
srun "$repo/build/bin/granwave" modes "$input" --realizations "$realizations" \
  --ranks-per-realization "$per" --out "results/${name}-modes.h5" "$@"
