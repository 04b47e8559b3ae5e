#!/usr/bin/env bash
# Every polydisperse result of docs/validation.md, "Weak polydispersity" (thesis 4.1.3 and
# 5.1): the Da = 2 delta ensembles (linear, frictional and Hertz; P and S; the 8x8 section;
# the 10x and 100x smaller pulses), the speed against Da with the stiffness-tensor speed
# (Fig. 4.9 left) and the frictional coordination row; then the reports, tables and figures.
# Resumable: an ensemble whose file exists is not run again (a half-done one resumes from its
# .parts/), nor a Da-sweep packing whose analysis JSON exists, nor a finished step.
# usage: [REALIZATIONS=16] [ONLY="lin_p fric_s da coordination ..."] [MPIRUN="mpirun -n 2"]
#        [SETS="--set key=value ..."] [FIGURES=DIR] [REPORT_ONLY=1]
#        scripts/poly_ensembles.sh [OUT=results/poly]
# REPORT_ONLY=1 runs nothing new: it reports on, and tabulates, what OUT already holds (an
# ensemble stopped half-way from its finished realizations).
# Writes OUT/LABEL.h5 (ensembles), OUT/LABEL.json (their reports), OUT/tables.md,
# OUT/da/daX_sN.json and OUT/speed_vs_da.md, OUT/coordination_kt02.md, and
# docs/figures/poly_LABEL_*.png, docs/figures/poly_speed_vs_da.png.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
granwave=${GRANWAVE:-$repo/build/bin/granwave}
python=/usr/bin/python3
out=${1:-$repo/results/poly}
n=${REALIZATIONS:-16}
mpirun=${MPIRUN:-mpirun -n 2}
figures=${FIGURES:-$repo/docs/figures}
sets=${SETS:-}  # more --set arguments for every run (a quick smoke test: shorter bars)
mkdir -p "$out/da"
s_wave="--set 'source.velocity=[0.01, 0.0, 0.0]' --field v_x"
# label | input | extra arguments of `granwave ensemble`
cases=(
  "lin_p|poly_p_wave_da2|"
  "lin_s|poly_p_wave_da2|$s_wave"
  "hertz_p|poly_p_wave_da2_hertz|"
  "hertz_s|poly_p_wave_da2_hertz|$s_wave"
  "lin_p_v10|poly_p_wave_da2|--set 'source.velocity=[0.0, 0.0, 0.001]'"
  "lin_p_v100|poly_p_wave_da2|--set 'source.velocity=[0.0, 0.0, 0.0001]'"
  "fric_p|poly_p_wave_da2_kt02|"
  "fric_s|poly_p_wave_da2_kt02|$s_wave"
  "lin_p_8x8|poly_p_wave_da2|--set packing.nx=8 --set packing.ny=8"
)
wanted() { [[ -z "${ONLY:-}" || " $ONLY " == *" $1 "* ]]; }
report_only=${REPORT_ONLY:-}

for entry in "${cases[@]}"; do
  IFS='|' read -r label input extra <<< "$entry"
  wanted "$label" || continue
  file=$out/$label.h5
  # an unfinished ensemble is reported from the realizations it has done
  [[ -n $report_only && ! -f $file && ! -d $file.parts ]] && continue
  if [[ ! -f $file && -z $report_only ]]; then
    echo "poly_ensembles: $label ($input $extra)"
    eval "nice -n 10 $mpirun \"$granwave\" ensemble \"$repo/inputs/$input.toml\" \
      --realizations $n --ranks-per-realization 1 $extra $sets --out \"$file\"" > "$out/$label.log"
  fi
  "$python" "$repo/scripts/poly_ensemble_report.py" "$file" --label "$label" --json \
    --figures "$figures" --prefix "poly_${label}_" > "$out/$label.json"
  if [[ $label == lin_p_v* || $label == lin_p ]]; then
    # thesis 5.1.4: for the smaller pulses the cut-off averaging used f > 3 kHz, k > 12/m
    # only (k = 1/lambda there; 2 pi 12 = 75.4 rad/m here)
    "$python" "$repo/scripts/poly_ensemble_report.py" "$file" --label "${label}_thesis_cut" \
      --json --fit 3e3 8e3 --k-min 75.4 > "$out/${label}_thesis_cut.json"
  fi
done

# Fig. 4.9 left: one run per packing, analyzed for v_m and the tensor's V_pz (Da = 0 is the
# crystal: one packing)
da_run() {  # Da/delta seed
  local json=$out/da/da$1_s$2.json run=$out/da/da$1_s$2.h5
  [[ -f $json || -n $report_only ]] && return 0
  nice -n 10 "$granwave" run "$repo/inputs/poly_p_wave_da2.toml" --quiet \
    --set packing.polydispersity.half_width="$1e-6" --set packing.polydispersity.seed="$2" \
    $sets --out "$run" &&
    nice -n 10 "$granwave" analyze "$run" --json > "$json.partial" &&
    mv "$json.partial" "$json" &&
    rm -f "$run" "${run%.h5}.analysis.h5" "$run.xdmf"
}
if wanted da; then
  export -f da_run
  export out repo granwave sets report_only
  { echo "0 1"; for da in 0.5 1 1.5 2; do for s in $(seq 1 "$n"); do echo "$da $s"; done; done; } |
    xargs -P 2 -L 1 bash -c 'da_run "$0" "$1"'
  "$python" "$repo/scripts/poly_speed_vs_da.py" "$out"/da/da*_s*.json \
    --figure "$figures/poly_speed_vs_da.png" > "$out/speed_vs_da.md"
fi

if wanted coordination && [[ -z $report_only && ! -f $out/coordination_kt02.md ]]; then
  INPUTS=poly_p_wave_da2_kt02 nice -n 10 "$repo/scripts/poly_coordination.sh" 8 $sets \
    > "$out/coordination_kt02.md.partial"
  mv "$out/coordination_kt02.md.partial" "$out/coordination_kt02.md"
fi

jsons=()
for entry in "${cases[@]}"; do
  label=${entry%%|*}
  for j in "$out/$label.json" "$out/${label}_thesis_cut.json"; do
    [[ -s $j ]] && jsons+=("$j")
  done
done
if (( ${#jsons[@]} )); then "$python" "$repo/scripts/poly_tables.py" "${jsons[@]}" > "$out/tables.md"; fi
echo "poly_ensembles: tables in $out/tables.md, $out/speed_vs_da.md, $out/coordination_kt02.md"
