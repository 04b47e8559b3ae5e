#!/usr/bin/env bash
# A failure met by one rank only, while the others go on into the next collective, ends the
# whole job with that rank's message and the failure's exit status instead of a hang
# (ctest's TIMEOUT catches a hang). The failure comes from GRANWAVE_DEBUG_FAIL=RANK:STEP[:input].
# Usage: one_rank_fails.sh GRANWAVE INPUT RANKS FAILURE EXPECTED_STATUS EXPECTED_MESSAGE WORKDIR
set -uo pipefail
granwave=$1 input=$2 ranks=$3 failure=$4 expected_status=$5 expected=$6 work=$7
mkdir -p "$work" && rm -f "$work/run.h5"*
GRANWAVE_DEBUG_FAIL=$failure mpirun --oversubscribe -n "$ranks" "$granwave" run "$input" \
  --set packing.layers=30 --set run.duration=1e-4 --set output.progress=false \
  --out "$work/run.h5" > "$work/stdout" 2> "$work/stderr"
status=$?
cat "$work/stderr"
if [ "$status" -ne "$expected_status" ]; then
  echo "exit status $status, expected $expected_status"
  exit 1
fi
grep -qF -- "$expected" "$work/stderr" || { echo "no '$expected' on stderr"; exit 1; }
echo "ended with status $status and the message"
