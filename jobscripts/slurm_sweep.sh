#!/usr/bin/env bash
# A parameter sweep under SLURM as a job array: one `granwave run` per value of one key.
#   sbatch --array=0-4 jobscripts/slurm_sweep.sh inputs/fcc_p_wave.toml contact.kt 0 1e4 2e4 5e4 1e5
# arguments: INPUT.toml KEY VALUE0 VALUE1 ...; array task i runs with --set KEY=VALUEi.
#SBATCH --job-name=granwave-sweep
#SBATCH --ntasks=4
#SBATCH --time=00:30:00
#SBATCH --output=granwave-sweep-%A_%a.log
set -euo pipefail
input=${1:?usage: sbatch --array=0-N slurm_sweep.sh INPUT.toml KEY VALUE...}
key=${2:?key to sweep}
shift 2
values=("$@")
i=${SLURM_ARRAY_TASK_ID:-0}
[ "$i" -lt "${#values[@]}" ] || { echo "no value for array index $i" >&2; exit 2; }
value=${values[$i]}
repo=${SLURM_SUBMIT_DIR:-$(pwd)}
name=$(basename "$input" .toml)
mkdir -p results
srun "$repo/build/bin/granwave" run "$input" --set "$key=$value" \
  --out "results/${name}-${key}=${value}.h5"
