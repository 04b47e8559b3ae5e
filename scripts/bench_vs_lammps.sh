#!/usr/bin/env bash
# granwave against LAMMPS, side by side on this machine (docs/performance.md):
#   1. one core each, 4x4x200 frictionless (gran/hooke) and frictional (gran/hooke/history),
#      same packing and step count, per-layer recording in both, N interleaved repetitions;
#   2. granwave 8x8x800, mpirun -n 1 vs -n 2 (add --lammps-mpi for LAMMPS 1 vs 2 ranks);
#   3. bench_mpi_phases: per-step compute and communication times for the weak-scaling
#      estimate.
# The binaries are copied to a fresh directory first, so that a concurrent rebuild of
# BUILD cannot change them mid-measurement; the commit is printed with the results.
#
#   scripts/bench_vs_lammps.sh [--build DIR] [--workdir DIR] [bench_vs_lammps.py options]
#   e.g. scripts/bench_vs_lammps.sh --reps 5 --mpi-reps 3 --lammps-mpi
#        scripts/bench_vs_lammps.sh --reps 5 --simd-targets all --max-others 0.1
# Default options: --reps 5 --mpi --quiet-below 0.3 --max-others 0.1 --phases
# <bench_mpi_phases>. Any option given replaces all the defaults (then pass --mpi and
# --phases yourself; the frozen bench_mpi_phases is available to the options as @PHASES@).
# --quiet-below: wait before each run until other work keeps fewer cores busy;
# --max-others: repeat a measurement (pair) if other work was busy meanwhile.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="$ROOT/build"
STAMP="$(date +%Y%m%d-%H%M%S)"
WORKDIR="/tmp/granwave-bench-$STAMP"
ARGS=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) BUILD="$2"; shift 2 ;;
    --workdir) WORKDIR="$2"; shift 2 ;;
    *) ARGS+=("$1"); shift ;;
  esac
done

FROZEN="/tmp/bench-granwave-$STAMP"
mkdir -p "$FROZEN" "$WORKDIR"
cp "$BUILD/bin/granwave" "$FROZEN/granwave"
HAVE_PHASES=0
if [[ -x "$BUILD/bin/bench_mpi_phases" ]]; then
  cp "$BUILD/bin/bench_mpi_phases" "$FROZEN/bench_mpi_phases"
  HAVE_PHASES=1
fi
if [[ ${#ARGS[@]} -eq 0 ]]; then
  ARGS=(--reps 5 --mpi --quiet-below 0.3 --max-others 0.1)
  [[ $HAVE_PHASES == 1 ]] && ARGS+=(--phases "$FROZEN/bench_mpi_phases")
else
  for i in "${!ARGS[@]}"; do ARGS[$i]="${ARGS[$i]//@PHASES@/$FROZEN/bench_mpi_phases}"; done
fi

# Open MPI refuses root without these; LAMMPS's OpenMP styles must not take the 2nd core.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1

source "$ROOT/scripts/bench_common.sh"
describe_build "$BUILD"
echo "granwave commit: $COMMIT"
echo "binaries frozen in $FROZEN (from $BUILD/bin); work directory $WORKDIR"
machine_line
echo "LAMMPS: $(/usr/bin/lmp -h | sed -n '2p' | sed 's/^ *//')"
"$FROZEN/granwave" --version | grep -E '^(SIMD|build)'
echo
exec /usr/bin/python3 "$ROOT/scripts/bench_vs_lammps.py" --granwave "$FROZEN/granwave" \
  --lammps /usr/bin/lmp --workdir "$WORKDIR" "${ARGS[@]}"
