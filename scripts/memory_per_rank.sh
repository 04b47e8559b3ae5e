#!/usr/bin/env bash
# Peak resident memory of every rank of a short run of a long bar (10 steps, a checkpoint
# at every sample), for several rank counts: the numbers of docs/performance.md, "Memory
# per rank". Oversubscribed ranks are fine: memory does not depend on the cores.
# With --resume, what is measured is `run --resume` of that run (written once, on one
# process) for 10 more steps: every rank reads its slab of the checkpoint.
#   bash scripts/memory_per_rank.sh [--resume] [BUILD_DIR] [LAYERS] [RANKS ...]
# defaults: build 62500 (the 4x4x62500 bar, 1M particles) 1 2 4
set -euo pipefail
cd "$(dirname "$0")/.."
resume=false
if [ "${1:-}" = --resume ]; then resume=true; shift; fi
build=${1:-build}
layers=${2:-62500}
shift $(($# < 2 ? $# : 2))
ranks=("$@")
[ ${#ranks[@]} -gt 0 ] || ranks=(1 2 4)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run_args=(run inputs/fcc_p_wave.toml --set packing.layers="$layers" --set output.progress=false
  --set output.checkpoint_every=1 --quiet)
what="10 steps, checkpoint every sample"
if $resume; then
  what="run --resume of 10 more steps from a checkpoint written on 1 process"
  "$build/bin/granwave" "${run_args[@]}" --set run.duration=2e-6 --out "$work/first.h5" \
    2>"$work/err" >/dev/null || { cat "$work/err" >&2; exit 1; }
fi
echo "4x4x$layers bar ($((16 * layers)) particles), fcc_p_wave.toml, $what"
echo "ranks | peak RSS of each rank (MB, sorted) | largest | largest / 1-rank | file MB"
one=""
for p in "${ranks[@]}"; do
  rm -f "$work"/m.h5* "$work"/rss.*
  extra=(--set run.duration=2e-6)
  if $resume; then
    cp "$work/first.h5" "$work/m.h5"
    extra=(--set run.duration=4e-6 --resume)
  fi
  # Each rank's peak into a file of its own (Open MPI names the rank in the environment).
  mpirun --oversubscribe -np "$p" sh -c \
    '/usr/bin/time -f "%M" -o "$0/rss.$OMPI_COMM_WORLD_RANK" "$@"' "$work" \
    "$build/bin/granwave" "${run_args[@]}" "${extra[@]}" --out "$work/m.h5" \
    2>"$work/err" >/dev/null || { cat "$work/err" >&2; exit 1; }
  mapfile -t kb < <(cat "$work"/rss.* | sort -n)
  [ ${#kb[@]} -eq "$p" ] || { echo "expected $p memory figures, got ${#kb[@]}" >&2; exit 1; }
  largest=$(printf '%s\n' "${kb[@]}" | sort -n | tail -1)
  [ -n "$one" ] || one=$largest
  list=$(printf '%s\n' "${kb[@]}" | awk '{printf "%s%.0f", (NR>1?" ":""), $1/1024}')
  size=$(du -m "$work/m.h5" | cut -f1)
  awk -v p="$p" -v l="$list" -v m="$largest" -v o="$one" -v s="$size" \
    'BEGIN{printf "%d | %s | %.0f | %.2f | %s\n", p, l, m/1024, m/o, s}'
done
