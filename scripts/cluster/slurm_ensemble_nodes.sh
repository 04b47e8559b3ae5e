#!/usr/bin/env bash
# An ensemble spread over nodes under Slurm: R realizations (seeds) on all tasks of the
# job, g ranks per realization (docs/user-guide.md "Running on a cluster"):
#   sbatch scripts/cluster/slurm_ensemble_nodes.sh INPUT.toml R [g] [granwave options]...
# e.g. sbatch scripts/cluster/slurm_ensemble_nodes.sh inputs/poly_p_wave_da2.toml 512 1
# g must divide the task count; with g = 1 each task runs its own realizations and no
# rank waits for another. The realization files go to FILE.h5.parts/ in the output
# directory; resubmitting the same command skips the finished ones, and the ensemble
# file is the same bits however the job was split or interrupted.
#SBATCH --job-name=granwave-ensemble
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=128
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=granwave-ensemble-%j.log
set -euo pipefail
repo=${SLURM_SUBMIT_DIR:-$(pwd)}
input=${1:?usage: sbatch slurm_ensemble_nodes.sh INPUT.toml REALIZATIONS [RANKS_PER_REALIZATION]}
realizations=${2:?the number of realizations}
per=${3:-1}
shift $(($# < 3 ? $# : 3))
source "$repo/scripts/cluster/io_hints.sh"
granwave_output_dir "$repo"
name=$(basename "$input" .toml)
# No job id in the name: a resubmission must find the .parts of the first job.
srun --cpu-bind=cores "$repo/build/bin/granwave" ensemble "$input" \
  --realizations "$realizations" --ranks-per-realization "$per" \
  --out "$out_dir/${name}-ensemble.h5" "$@"
