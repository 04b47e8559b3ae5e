#!/usr/bin/env bash
# Wall time of a large ensemble (docs/performance.md, "Ensemble of 1000 realizations"):
# `granwave ensemble` of the Da = 2 delta bar (FIRE relaxation to rest, then the P wave),
# REPS times on RANKS ranks in groups of one rank, one Markdown row per run (wall, CPU
# of all ranks, wall per realization, the file's size), then the median wall time and
# whether every run's /ensemble is the same bit for bit (h5diff against the first).
# usage: scripts/bench_ensemble.sh [BUILD=build] [REALIZATIONS=1000] [RANKS=2] [REPS=3]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$repo/build}
realizations=${2:-1000}
ranks=${3:-2}
reps=${4:-3}
input=${INPUT:-$repo/inputs/poly_p_wave_da2.toml}
source "$repo/scripts/bench_common.sh"
describe_build "$build"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "granwave: $COMMIT"
machine_line
echo "input: ${input#"$repo"/}, $realizations realizations, $ranks ranks, groups of 1 rank"
echo
echo "| run | start | wall s | CPU s (all ranks) | wall per realization s | file MB |"
echo "|---|---|---|---|---|---|"
walls=()
for rep in $(seq 1 "$reps"); do
  out=$work/ensemble_$rep.h5
  start=$(date +%H:%M:%S)
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 /usr/bin/time -f "%e %U %S" \
    -o "$work/time.txt" mpirun --oversubscribe -n "$ranks" "$build/bin/granwave" ensemble \
    "$input" --realizations "$realizations" --ranks-per-realization 1 --out "$out" \
    > "$work/log_$rep.txt" 2>&1 || { tail -20 "$work/log_$rep.txt" >&2; exit 1; }
  read -r wall user sys < "$work/time.txt"
  walls+=("$wall")
  awk -v r="$rep" -v s="$start" -v w="$wall" -v u="$user" -v y="$sys" -v n="$realizations" \
    -v f="$(stat -c %s "$out")" \
    'BEGIN { printf "| %d | %s | %.1f | %.1f | %.3f | %.0f |\n", r, s, w, u + y, w / n, f / 1e6 }'
  if [ "$rep" -gt 1 ]; then
    if h5diff "$work/ensemble_1.h5" "$out" /ensemble > /dev/null; then
      same+=" $rep"
    else
      differs+=" $rep"
    fi
    rm -f "$out"
  fi
done
echo
printf '%s\n' "${walls[@]}" | sort -g |
  awk '{ w[NR] = $1 } END { printf "median wall: %.1f s (%.1f min)\n", w[int((NR + 1) / 2)], w[int((NR + 1) / 2)] / 60 }'
[ "$reps" -lt 2 ] || echo "/ensemble equal to run 1 (h5diff):${same:- none}; differs:${differs:- none}"
