#!/usr/bin/env bash
# The PBS Pro (and OpenPBS) variant of slurm_ensemble.sh:
#   qsub -l select=2:ncpus=16:mpiprocs=16 -v INPUT=inputs/poly_p_wave_da2.toml,REALIZATIONS=128,PER=1 jobscripts/pbs_ensemble.sh
# Torque has no `select`: there, replace the `-l select=...` line below by
# `#PBS -l nodes=1:ppn=16` and ask with `qsub -l nodes=2:ppn=16 -v ...`; the rest of the
# script (PBS_O_WORKDIR, PBS_NODEFILE, -v, -j oe) reads the same under both.
# Resubmitting the same command resumes (finished realizations are skipped). The log
# (progress with ETA) is results/NAME-ensemble.log, beside the ensemble file.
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
