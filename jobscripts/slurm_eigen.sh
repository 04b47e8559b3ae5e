#!/usr/bin/env bash
# Eigenmodes of a (relaxed) packing under SLURM: first save the packing once with
# `granwave relax INPUT.toml --out results/packing.h5`, then
#   sbatch jobscripts/slurm_eigen.sh inputs/EIGEN_INPUT.toml results/packing.h5
# arguments: INPUT.toml [PACKING.h5] [extra granwave options]; with PACKING.h5 the input's
# packing is replaced by the saved one (packing.type = "file").
#SBATCH --job-name=granwave-eigen
#SBATCH --ntasks=8
#SBATCH --time=01:00:00
#SBATCH --output=granwave-eigen-%j.log
set -euo pipefail
input=${1:?usage: sbatch slurm_eigen.sh INPUT.toml [PACKING.h5]}
shift
packing=()
if [ $# -gt 0 ] && [[ "$1" == *.h5 ]]; then
  packing=(--set packing.type=file --set "packing.path=\"$1\"")
  shift
fi
repo=${SLURM_SUBMIT_DIR:-$(pwd)}
name=$(basename "$input" .toml)
mkdir -p results
srun "$repo/build/bin/granwave" eigen "$input" "${packing[@]}" \
  --out "results/${name}-eigen-${SLURM_JOB_ID:-local}.h5" "$@"
