#!/usr/bin/env bash
# Fault injection for write failures (issue 15, case 6): every subcommand that writes a file
# runs with the file-size limit (ulimit -f) far below what it writes and SIGXFSZ ignored, so
# its writes fail with EFBIG the way they fail with ENOSPC on a full disk. Each must exit 1
# with HDF5's reason, never crash (a crash in HDF5's exit handler gave 139 before), and
# leave no file that claims to be complete. The same again for a run on 2 ranks.
# Usage: write_failure.sh GRANWAVE SOURCE_DIR WORKDIR
set -uo pipefail
granwave=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
python=/usr/bin/python3
failures=0

# Whether any .h5 below the work directory reads as complete = 1.
claims_complete() {
  "$python" - "$@" <<'PY'
import sys, glob, h5py
for path in glob.glob("**/*.h5*", recursive=True):
    try:
        with h5py.File(path, "r") as f:
            if int(f.attrs.get("complete", 0)) == 1:
                print(path); sys.exit(0)
    except Exception:
        pass
sys.exit(1)
PY
}

# check NAME LIMIT_KB [mpirun ARGS... --] GRANWAVE ARGS...: the limit applies to granwave
# alone (mpirun needs to write its own session files).
check() {
  local name=$1 limit_kb=$2; shift 2
  local launcher=()
  if [ "$1" = mpirun ]; then
    while [ "$1" != -- ]; do launcher+=("$1"); shift; done
    shift
  fi
  rm -rf out && mkdir out
  "${launcher[@]}" bash -c "trap '' XFSZ; ulimit -f $limit_kb; exec \"\$@\"" limited "$@" \
    > out/log 2>&1
  local status=$?
  if [ "$status" -ne 1 ]; then
    echo "FAIL $name: exit status $status, expected 1"; tail -5 out/log; failures=$((failures + 1))
  elif ! grep -q "File too large" out/log; then
    echo "FAIL $name: the message does not give the reason"; tail -5 out/log; failures=$((failures + 1))
  elif complete=$(claims_complete); then
    echo "FAIL $name: $complete claims to be complete"; failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
}

in=$source/inputs/fcc_p_wave.toml
poly=$source/inputs/poly_p_wave_da2.toml
quiet=(--set output.progress=false)
check run 100 "$granwave" run "$in" --out out/run.h5 --set packing.layers=40 "${quiet[@]}"
check run_late 400 "$granwave" run "$in" --out out/run.h5 --set packing.layers=40 "${quiet[@]}"
check relax 20 "$granwave" relax "$poly" --out out/packing.h5 --set packing.layers=12
check lattice 1 "$granwave" lattice "$in" --out out/lattice.h5
check master_equation 20 "$granwave" master-equation --modes 8,10 --out out/me.h5
check ensemble 1 "$granwave" ensemble "$poly" --realizations 2 --out out/ens.h5 \
  --set packing.layers=12 --set run.duration=5e-5 "${quiet[@]}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
check run_2_ranks 100 mpirun --oversubscribe -n 2 -- "$granwave" run "$in" --out out/run.h5 \
  --set packing.layers=40 "${quiet[@]}"
[ "$failures" -eq 0 ] || { echo "$failures case(s) failed"; exit 1; }
