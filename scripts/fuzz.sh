#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang, ASan + UBSan; docs/testing.md) and runs
# one of them for a given time on a corpus directory. Not part of .ci/run.
# Usage: scripts/fuzz.sh TARGET MINUTES [CORPUS_DIR]
#   TARGET      fuzz_input (TOML bytes) or fuzz_hdf5_files (damaged packing and run files)
#   CORPUS_DIR  kept between sessions (default fuzz-work/TARGET/corpus); seeded from inputs/
#               (fuzz_input) or tests/fuzz/regressions (fuzz_hdf5_files) when empty.
# Findings (crash-*, timeout-*, oom-*) land in fuzz-work/TARGET/findings; the run's log, with
# libFuzzer's final cov/ft and execution counts, in fuzz-work/TARGET/fuzz-0.log.
#   scripts/fuzz.sh --remake-templates GRANWAVE_BINARY   remakes tests/fuzz/files/*.h5.
set -euo pipefail
source_dir=$(cd "$(dirname "$0")/.." && pwd)
build=${FUZZ_BUILD_DIR:-$source_dir/build-fuzz}
files=$source_dir/tests/fuzz/files

if [ "${1:-}" = --remake-templates ]; then
  granwave=$2 work=$(mktemp -d)
  (cd "$work" && "$granwave" run "$files/template.toml" --out run.h5 &&
     "$granwave" relax "$files/template.toml" --out packing.h5)
  cp "$work/run.h5" "$work/packing.h5" "$files/"
  rm -rf "$work"
  exit 0
fi
[ $# -ge 2 ] || { sed -n 4,11p "$0"; exit 2; }
target=$1 minutes=$2
work=$source_dir/fuzz-work/$target
corpus=${3:-$work/corpus}

launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache
                                          -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S "$source_dir" -B "$build" -DGRANWAVE_FUZZ=ON -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" > /dev/null
cmake --build "$build" -j2 --target "$target"

mkdir -p "$corpus" "$work/findings"
if [ -z "$(ls -A "$corpus")" ]; then
  case $target in
    fuzz_input) cp "$source_dir"/inputs/*.toml "$files/template.toml" "$corpus/" ;;
    fuzz_hdf5_files) cp "$source_dir"/tests/fuzz/regressions/fuzz_hdf5_files/* "$corpus/" ;;
  esac
fi
export GRANWAVE_FUZZ_FILES=$files
extra=()
# Its inputs are choices of damage, not text: long ones from the start (no slow length ramp).
[ "$target" = fuzz_hdf5_files ] && extra=(-len_control=0 -max_len=1024)
# The input's keys and tables as ready-made pieces.
[ "$target" = fuzz_input ] && extra=(-dict="$source_dir/tests/fuzz/input.dict")
# -jobs=1: libFuzzer runs in one child process, its log in fuzz-0.log.
cd "$work"
nice -n 10 "$build/bin/$target" "$corpus" -jobs=1 -workers=1 -max_total_time=$((minutes * 60)) \
  -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$work/findings/" "${extra[@]}" || true
cp fuzz-0.log "session-$(date -u +%Y%m%dT%H%M).log"  # the next session overwrites fuzz-0.log
echo "== $target: $minutes min; final stats (fuzz-0.log) =="
grep -E "^#[0-9]+ +(DONE|pulse)|stat::|ERROR|SUMMARY" fuzz-0.log | tail -12
echo "findings: $(find "$work/findings" -type f | wc -l) in $work/findings"
