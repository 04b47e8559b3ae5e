#!/usr/bin/env bash
# The PBS / Torque variant of slurm_ensemble.sh:
#   qsub -l select=2:ncpus=16:mpiprocs=16 -v INPUT=inputs/poly_p_wave_da2.toml,REALIZATIONS=128,PER=1 jobscripts/pbs_ensemble.sh
# Resubmitting the same command resumes (finished realizations are skipped).
#PBS -N granwave-ensemble
#PBS -l select=1:ncpus=16:mpiprocs=16
#PBS -l walltime=02:00:00
#PBS -j oe
set -euo pipefail
cd "${PBS_O_WORKDIR:-$(pwd)}"
input=${INPUT:?set INPUT=path/to/input.toml with qsub -v}
realizations=${REALIZATIONS:?set REALIZATIONS with qsub -v}
per=${PER:-1}
ranks=$(wc -l < "${PBS_NODEFILE:?not inside a PBS job}")
name=$(basename "$input" .toml)
mkdir -p results
mpirun -n "$ranks" build/bin/granwave ensemble "$input" --realizations "$realizations" \
  --ranks-per-realization "$per" --out "results/${name}-ensemble.h5" ${EXTRA:-}
