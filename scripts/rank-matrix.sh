#!/usr/bin/env bash
# The full rank-count matrix: the shipped P wave, frictional S wave and a relaxed
# polydisperse packing, unchanged, under mpirun -n 1 to 7 (with and without
# GRANWAVE_DEBUG_JITTER), each compared bit for bit with the one-process run. Not part of
# scripts/test.sh (it takes long on a small machine); the quick matrix there covers the
# same decisions on short bars. Extra arguments go to ctest (e.g. -R full_p_jitter).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --test-dir build -C RankMatrix -L '^rank_matrix$' --output-on-failure "$@"
