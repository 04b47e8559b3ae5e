#!/usr/bin/env bash
# The same long-bar run as slurm_long_bar.sh, launched with Open MPI's mpirun and a
# hostfile: for clusters without srun integration, or a set of workstations.
#   HOSTFILE=hosts RANKS=512 bash scripts/cluster/mpirun_long_bar.sh [INPUT.toml] [options]...
# Inside a Slurm allocation the hostfile is made from SLURM_JOB_NODELIST (one line per node
# with its slots); outside one, HOSTFILE names a file of lines "node slots=N", and without
# it the job runs on this host only. RANKS defaults to the hostfile's slots. Output and
# hints as in slurm_long_bar.sh ($GRANWAVE_OUTPUT_DIR, io_hints.sh). Every host must see
# the repository and the output directory at the same paths.
#SBATCH --job-name=granwave-bar-mpirun
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=128
#SBATCH --time=04:00:00
#SBATCH --output=granwave-bar-mpirun-%j.log
set -euo pipefail
repo=${SLURM_SUBMIT_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}
input=${1:-$repo/inputs/fcc_p_wave.toml}
[ $# -gt 0 ] && shift
source "$repo/scripts/cluster/io_hints.sh"
granwave_output_dir "$repo"
hostfile=${HOSTFILE:-}
if [ -z "$hostfile" ] && [ -n "${SLURM_JOB_NODELIST:-}" ]; then
  hostfile="$out_dir/hosts-${SLURM_JOB_ID}"
  scontrol show hostnames "$SLURM_JOB_NODELIST" |
    sed "s/\$/ slots=${SLURM_NTASKS_PER_NODE:-1}/" > "$hostfile"
fi
if [ -z "$hostfile" ]; then
  # As many slots as cores: more RANKS need GRANWAVE_MPIRUN_FLAGS=--oversubscribe, and then
  # Open MPI knows the cores are shared and lets waiting ranks yield (slots beyond the
  # cores would make them spin, and a 3-rank test on 2 cores 20x slower).
  hostfile="$out_dir/hosts-local"
  echo "localhost slots=$(nproc)" > "$hostfile"
fi
slots=$(awk '{ for (i = 2; i <= NF; ++i) if ($i ~ /^slots=/) { sub("slots=", "", $i); n += $i } }
             END { print n }' "$hostfile")
ranks=${RANKS:-$slots}
layers=${GRANWAVE_LAYERS-200000}  # set GRANWAVE_LAYERS= to keep the input's
name=$(basename "$input" .toml)
out="$out_dir/${name}-${SLURM_JOB_ID:-local}-mpirun.h5"
# -x passes the hints (and the root permission, if set) to the remote ranks; ranks are
# placed by core, filling one node before the next, so that z neighbours share a node.
env_args=()
for var in ROMIO_HINTS OMPI_MCA_io OMPI_MCA_fcoll OMPI_MCA_io_ompio_num_aggregators \
            OMPI_MCA_io_ompio_bytes_per_agg OMPI_ALLOW_RUN_AS_ROOT OMPI_ALLOW_RUN_AS_ROOT_CONFIRM; do
  if [ -n "${!var:-}" ]; then env_args+=(-x "$var"); fi
done
# GRANWAVE_BIND=none for more ranks than cores (a test on a workstation, with
# GRANWAVE_MPIRUN_FLAGS=--oversubscribe).
mpirun --hostfile "$hostfile" -n "$ranks" --map-by core --bind-to "${GRANWAVE_BIND:-core}" \
  "${env_args[@]}" \
  ${GRANWAVE_MPIRUN_FLAGS:-} "$repo/build/bin/granwave" run "$input" \
  ${layers:+--set "packing.layers=$layers"} --set output.checkpoint_every=100 \
  --set output.progress=false --out "$out" "$@"
echo "run file: $out"
