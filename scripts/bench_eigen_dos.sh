#!/usr/bin/env bash
# Wall and CPU time of the kernel-polynomial DOS (granwave eigen, method "dos") on the
# regular periodic 4x4xL bars of inputs/eigen_dos_large.toml, every run under
# /usr/bin/time -v, and the median of the repetitions: the figures of docs/performance.md,
# "Density of states (kernel polynomial method)". The machine is shared, so CPU seconds
# (user + sys of all ranks) and the load average before each run are printed with it.
#   bash scripts/bench_eigen_dos.sh [--build DIR] [--ranks P] [--reps R] [LAYERS ...]
# defaults: build, 2 ranks, 3 repetitions, layers 21000 (1,008,000 DOFs) and 210000
# (10,080,000 DOFs); extra --set words go after `--`: ... 21000 -- --set eigen.count_checks=1
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/bench_common.sh
build=build ranks=2 reps=3 layers=() extra=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --build) build=$2; shift 2 ;;
    --ranks) ranks=$2; shift 2 ;;
    --reps) reps=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) layers+=("$1"); shift ;;
  esac
done
[[ ${#layers[@]} -gt 0 ]] || layers=(21000 210000)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
describe_build "$build"
work=$(mktemp -d /tmp/bench-eigen-dos-XXXXXX)
trap 'rm -rf "$work"' EXIT
# A copy: a rebuild during the measurement must not change the binary under test.
cp "$build/bin/granwave" "$work/granwave"
echo "commit: $COMMIT"
machine_line
echo "flags: $(lscpu | sed -n 's/^Flags: *//p' | tr ' ' '\n' | grep -E '^(avx2|avx512f|fma)$' | tr '\n' ' ')"
echo "layers | DOFs | rep | wall s | CPU s | load before | peak RSS of the largest process MB | vectors | count error | json wall s | network, assembly, moments, count checks s (rank 0)"
for l in "${layers[@]}"; do
  walls=() cpus=()
  for r in $(seq 1 "$reps"); do
    load=$(cut -d' ' -f1 /proc/loadavg)
    rm -f "$work"/dos.h5*
    /usr/bin/time -v -o "$work/time" mpirun -np "$ranks" "$work/granwave" eigen \
      inputs/eigen_dos_large.toml --set packing.layers="$l" "${extra[@]}" \
      --out "$work/dos.h5" --json > "$work/json" 2> "$work/err" ||
      { cat "$work/err" >&2; exit 1; }
    wall=$(awk -F': ' '/Elapsed/{n=split($2,t,":"); s=0; for(i=1;i<=n;i++) s=s*60+t[i]; print s}' "$work/time")
    cpu=$(awk -F': ' '/User time/{u=$2} /System time/{s=$2} END{printf "%.1f", u+s}' "$work/time")
    rss=$(awk -F': ' '/Maximum resident/{printf "%.0f", $2/1024}' "$work/time")
    read -r dofs vectors error jwall phases < <(/usr/bin/python3 -c '
import json, sys
j = json.load(open(sys.argv[1]))
p = j["phase_seconds"]
print(j["n_dofs"], j.get("kpm_vectors", "-"), "%.3g" % j.get("kpm_count_error", 0),
      round(j["wall_seconds"], 1),
      "/".join("%.1f" % p[k] for k in ("network", "assembly", "spectrum", "count_checks")))' "$work/json")
    echo "$l | $dofs | $r | $wall | $cpu | $load | $rss | $vectors | $error | $jwall | $phases"
    walls+=("$wall") cpus+=("$cpu")
  done
  median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END{print (NR%2 ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2)}'; }
  echo "median $l layers: wall $(median "${walls[@]}") s, CPU $(median "${cpus[@]}") s ($reps runs, $ranks ranks)"
done
