#!/usr/bin/env bash
# The whole tablet protocol of thesis 4.2 as one resumable job (docs/tablets.md):
# loose compression and sintering (shared by all samples), then per sample (Table 4.2)
# the pressure release, two relaxations and the sound test, and for sample A the
# uniaxial compression in 10 strain steps with a sound test after each.
#
#   jobscripts/tablet_protocol.sh [SAMPLE ...]     (default: A; samples A-F)
#
# Environment: GRANWAVE (binary, default build/bin/granwave), RANKS (MPI ranks per stage,
# default 1), OUT (default results/tablets), RELAX_SCALE (multiplies the durations of the
# release and the two relaxations, 200, 50 and 50; default 1 = the thesis's times),
# TIME_SCALE (multiplies every stage's duration but the sound tests', for a quick try of the
# chain: 0.002),
# STEPS (compression steps, default 10). Every stage writes a run file and its final state as a packing file; a
# stage whose packing file exists is skipped, and an interrupted stage is continued from
# its last checkpoint (`granwave run --resume`), so the job restarts where it stopped and
# may be run again and again until it is done.
set -euo pipefail
cd "$(dirname "$0")/.."
GRANWAVE=${GRANWAVE:-build/bin/granwave}
RANKS=${RANKS:-1}
OUT=${OUT:-results/tablets}
TIME_SCALE=${TIME_SCALE:-1}
RELAX_SCALE=${RELAX_SCALE:-1}
STEPS=${STEPS:-10}
PYTHON=/usr/bin/python3
INPUTS=inputs/tablets
mkdir -p "$OUT"
samples=("$@")
[ ${#samples[@]} -gt 0 ] || samples=(A)

launch() {
  if [ "$RANKS" -gt 1 ]; then
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
      mpirun --oversubscribe -n "$RANKS" "$GRANWAVE" "$@"
  else
    "$GRANWAVE" "$@"
  fi
}

duration_of() {  # the input's run.duration times TIME_SCALE (and RELAX_SCALE for stages 2-4)
  local scale=$TIME_SCALE
  # The sound test lasts as long as the pulse needs to cross the sample, whatever the scale.
  case $1 in */5_sound.toml) scale=1 ;; esac
  case $1 in */2_release.toml|*/3_symmetrize.toml|*/4_fix_test_axis.toml)
    scale=$("$PYTHON" -c "import sys; print(float(sys.argv[1]) * float(sys.argv[2]))" "$TIME_SCALE" "$RELAX_SCALE") ;;
  esac
  "$PYTHON" -c "import tomllib,sys; d=tomllib.load(open(sys.argv[1],'rb'))['run']['duration']; print(repr(d*float(sys.argv[2])))" "$1" "$scale"
}

# stage NAME INPUT FROM_PACKING [--set ...]: runs INPUT from FROM_PACKING ("" for none)
# into $OUT/NAME.h5 and $OUT/NAME.packing.h5, unless that packing file exists.
stage() {
  local name=$1 input=$2 from=$3
  shift 3
  local run=$OUT/$name.h5 packing=$OUT/$name.packing.h5
  mkdir -p "$(dirname "$run")"
  if [ -f "$packing" ]; then
    echo "[$name] done ($packing)"
    return
  fi
  local args=(run "$input" --out "$run" --final-packing "$packing"
              --set "run.duration=$(duration_of "$input")" "$@")
  [ -z "$from" ] || args+=(--set "packing.path=\"$from\"")
  local start=$SECONDS
  if [ -f "$run.partial" ] || [ -f "$run" ]; then
    echo "[$name] continuing $run from its last checkpoint"
    # Exit 2: the file cannot be continued (no checkpoint yet, damaged, another input),
    # so the stage starts again. Anything else (the energy monitor stopped the run, a
    # crash) is a result to look at: the file stays and the job stops.
    local status=0
    launch "${args[@]}" --resume || status=$?
    if [ "$status" -eq 2 ]; then
      echo "[$name] cannot continue $run: starting the stage again"
      rm -f "$run.partial"
      launch "${args[@]}"
    elif [ "$status" -ne 0 ]; then
      echo "[$name] stopped with exit status $status; $run.partial is kept (see the message" \
        "above): remove it to start the stage again, then run the job again" >&2
      exit "$status"
    fi
  else
    echo "[$name] $input -> $run"
    launch "${args[@]}"
  fi
  echo "[$name] finished in $((SECONDS - start)) s: $("$PYTHON" scripts/tablet_state.py "$packing")"
  if [[ $name == */sound_* ]]; then
    "$GRANWAVE" analyze "$run" --json > "$OUT/$name.analysis.json"
    "$GRANWAVE" analyze "$run" | sed -n 2,4p
  fi
}

kc_of() { case $1 in A|C|E) echo 1.0 ;; B|D|F) echo 5.0 ;; *) echo "unknown sample $1" >&2; exit 2 ;; esac; }
mu_of() { case $1 in A|B) echo 1.0 ;; C|D) echo 0.1 ;; E|F) echo 0.0 ;; esac; }

stage 0_loose_compression "$INPUTS/0_loose_compression.toml" ""
stage 1_sintering "$INPUTS/1_sintering.toml" "$OUT/0_loose_compression.packing.h5"
for s in "${samples[@]}"; do
  sample=(--set "contact.kc=$(kc_of "$s")" --set "contact.mu_s=$(mu_of "$s")" --set "contact.mu_d=$(mu_of "$s")")
  stage "$s/2_release" "$INPUTS/2_release.toml" "$OUT/1_sintering.packing.h5" "${sample[@]}"
  stage "$s/3_symmetrize" "$INPUTS/3_symmetrize.toml" "$OUT/$s/2_release.packing.h5" "${sample[@]}"
  stage "$s/4_fix_test_axis" "$INPUTS/4_fix_test_axis.toml" "$OUT/$s/3_symmetrize.packing.h5" "${sample[@]}"
  state=$OUT/$s/4_fix_test_axis.packing.h5
  stage "$s/sound_0" "$INPUTS/5_sound.toml" "$state" "${sample[@]}"
  [ "$s" = A ] || continue
  # Strain steps of eps_s = 0.00217 of the initial wall distance L0, half from each wall.
  half_step=$("$PYTHON" -c "import json,subprocess,sys; s=json.loads(subprocess.check_output([sys.executable,'scripts/tablet_state.py','--json',sys.argv[1]])); print(repr(0.5*0.00217*s['extent'][2]))" "$state")
  for m in $(seq 1 "$STEPS"); do
    stage "$s/compression_$m" "$INPUTS/6_compression_step.toml" "$state" "${sample[@]}" \
      --set "walls.z_lower.amplitude=$half_step" --set "walls.z_upper.amplitude=$half_step"
    state=$OUT/$s/compression_$m.packing.h5
    stage "$s/sound_$m" "$INPUTS/5_sound.toml" "$state" "${sample[@]}"
  done
done
echo "tablet protocol done: $OUT"
