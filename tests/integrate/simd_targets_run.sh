#!/usr/bin/env bash
# `granwave run` gives the same bits on every SIMD target this CPU runs: the run file of
# each (GRANWAVE_SIMD=NAME) equals the scalar target's in /signals, /packing, /snapshots and
# the final /checkpoint, for a frictionless P wave, a frictional S wave and cohesive walled tablets (contacts
# opening and closing, history, walls). /perf/simd_target names the target that ran.
# Usage: simd_targets_run.sh GRANWAVE SOURCE_DIR WORKDIR
set -euo pipefail
granwave=$1 source=$2 work=$3
mkdir -p "$work"
targets=$("$granwave" --version | sed -n 's/^SIMD: .*; this CPU runs \(.*\); compiled .*/\1/p')
echo "targets: $targets"
[[ "$targets" == *scalar* ]] || { echo "no scalar target in --version" >&2; exit 1; }
cases=(
  "p_wave $source/inputs/fcc_p_wave.toml --set packing.layers=40 --set run.duration=1e-4"
  "s_wave $source/inputs/fcc_s_wave_kt02.toml --set packing.layers=40 --set run.duration=1e-4
   --set output.checkpoint_every=10 --set output.snapshot_every=15"
  "tablet $source/tests/parallel/walled_loose_box.toml"
)
for case in "${cases[@]}"; do
  read -r -a words <<< "$(echo $case)"
  name=${words[0]} input=${words[1]} extra=("${words[@]:2}")
  for target in $targets; do
    GRANWAVE_SIMD=$target "$granwave" run "$input" "${extra[@]}" --set output.progress=false \
      --out "$work/$name.$target.h5" > /dev/null
    ran=$(/usr/bin/python3 -c 'import h5py,sys; print(h5py.File(sys.argv[1])["perf"].attrs["simd_target"])' \
      "$work/$name.$target.h5")
    [[ "$ran" == "$target" ]] || { echo "$name: asked for $target, /perf says $ran" >&2; exit 1; }
  done
  for target in $targets; do
    [[ $target == scalar ]] && continue
    echo "$name: $target against scalar"
    /usr/bin/python3 "$source/tests/parallel/compare_run_files.py" --checkpoint \
      "$work/$name.scalar.h5" "$work/$name.$target.h5"
  done
done
