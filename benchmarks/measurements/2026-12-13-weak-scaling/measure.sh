#!/usr/bin/env bash
# The inputs of scripts/bench_weak_scaling.py, about 40 s on 2 cores:
#   bash benchmarks/measurements/2026-12-13-weak-scaling/measure.sh [OUTDIR]
# (run from the repository root after a Release build; OUTDIR defaults to this directory).
set -euo pipefail
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
D="${1:-benchmarks/measurements/2026-12-13-weak-scaling}"
mkdir -p "$D"
STAMP=$(date +%s)
cp build/bin/bench_mpi_phases /tmp/ws_phases_$STAMP; cp build/bin/bench_kernels /tmp/ws_kernels_$STAMP
PH=/tmp/ws_phases_$STAMP
{ echo "commit $(git rev-parse --short HEAD) $(git status --porcelain | wc -l) modified files; $(date -u)"; uptime; } > $D/machine.txt
for r in 1 2 3; do
  uptime > $D/phases_2ranks_$r.json
  mpirun -n 2 $PH inputs/fcc_p_wave.toml --sync --out /tmp/ws_bench2_$r.h5 >> $D/phases_2ranks_$r.json
  uptime > $D/phases_4ranks_$r.json
  mpirun -n 4 --oversubscribe $PH inputs/fcc_p_wave.toml --set packing.layers=400 --out /tmp/ws_bench4_$r.h5 >> $D/phases_4ranks_$r.json
  uptime > $D/collectives_2ranks_$r.json
  mpirun -n 2 $PH --collectives 200 >> $D/collectives_2ranks_$r.json
  rm -f /tmp/ws_bench2_$r.h5 /tmp/ws_bench4_$r.h5
done
GRANWAVE_INPUTS=$PWD/inputs /tmp/ws_kernels_$STAMP --benchmark_filter='ProbeSampleHomeLayers' --benchmark_repetitions=5 \
  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
  --benchmark_out=$D/bench_kernels.json --benchmark_out_format=json > $D/bench_kernels.txt 2>&1
uptime >> $D/machine.txt
