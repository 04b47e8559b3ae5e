#!/usr/bin/env bash
# The ten-million-particle run of docs/performance.md ("A ten-million-particle bar"): the
# 4x4xLAYERS bar of inputs/fcc_p_wave.toml, 200 steps with a sample every 50 and a
# checkpoint every 2 samples, once without a break on FIRST ranks, and once in two pieces:
# 100 steps on FIRST ranks, then --resume to 200 steps on SECOND ranks. Prints each run's
# wall time and every rank's peak resident memory, the file size, and compares the two
# files (/signals, /packing, /checkpoint... value for value: compare_run_files.py).
#   bash scripts/ten_million_run.sh [BUILD_DIR] [WORK_DIR] [FIRST] [SECOND] [LAYERS]
# defaults: build, a new temporary directory (removed at the end), 1, 2, 600000 (9.6M
# particles). Needs about 21.5 GB of memory on one rank (more in all on two) and
# 17 + 2 x 15 GB of disk in WORK_DIR (a resume stages a copy of the file).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
work=${2:-}
first=${3:-1}
second=${4:-2}
layers=${5:-600000}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if [ -z "$work" ]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
mkdir -p "$work"
common=(--set packing.layers="$layers" --set output.interval=1e-5
        --set output.checkpoint_every=2 --set output.progress=false --quiet)
echo "4x4x$layers bar ($((16 * layers)) particles), fcc_p_wave.toml, dt 2e-7 s, sample every 50 steps"
lscpu | grep -E "^Model name" | sed 's/  */ /g'
echo "SIMD flags: $(grep -o -w -E 'avx2|fma|avx512f|avx512dq|avx512vl' /proc/cpuinfo | sort -u | tr '\n' ' ')"

# run NAME RANKS ARGS...: one granwave run, each rank's peak RSS into $work/rss.NAME.RANK
run() {
  local name=$1 ranks=$2
  shift 2
  rm -f "$work"/rss."$name".*
  local start end
  start=$(date +%s.%N)
  mpirun --oversubscribe -np "$ranks" sh -c \
    '/usr/bin/time -f "%M" -o "$0.$OMPI_COMM_WORLD_RANK" "$@"' "$work/rss.$name" \
    "$build/bin/granwave" run inputs/fcc_p_wave.toml "${common[@]}" "$@" \
    2>"$work/err.$name" >/dev/null || { cat "$work/err.$name" >&2; exit 1; }
  end=$(date +%s.%N)
  local rss
  rss=$(cat "$work"/rss."$name".* | sort -n | awk '{printf "%s%.0f", (NR>1?", ":""), $1/1024}')
  awk -v n="$name" -v p="$ranks" -v s="$start" -v e="$end" -v r="$rss" \
    'BEGIN{printf "%-22s %d rank(s): wall %.0f s, peak RSS per rank %s MB\n", n, p, e-s, r}'
}

rm -f "$work"/whole.h5* "$work"/pieces.h5*
run whole "$first" --set run.duration=4e-5 --out "$work/whole.h5"
run first_piece "$first" --set run.duration=2e-5 --out "$work/pieces.h5"
run resumed "$second" --set run.duration=4e-5 --out "$work/pieces.h5" --resume
echo "file: $(du -m "$work/whole.h5" | cut -f1) MB (whole), $(du -m "$work/pieces.h5" | cut -f1) MB (pieces)"
/usr/bin/python3 tests/parallel/compare_run_files.py --checkpoint "$work/whole.h5" "$work/pieces.h5"
