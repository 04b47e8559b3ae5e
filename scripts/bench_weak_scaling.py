#!/usr/bin/python3
"""Weak scaling on paper (docs/performance.md): a bar 100x longer on 100x the ranks.

Prices one step of a 4x4x(200*k) bar on 2*k ranks (default k = 100: 4x4x20000 = 320,000
particles on 200 ranks, the same 1600 particles and 100 layers per rank as 4x4x200 on 2
ranks) with the per-sample path of parallel output (home-rank layer sums, strays to the z
neighbours, one integer Allreduce per sample, collective writes of batches of samples):

  T = t_force                          compute, measured on 2 ranks (faster rank)
    + t_halo                           update_halo, 2 neighbours
    + t_max_all                        neighbour-list staleness check, every step
    + (t_probe_home + t_reduce(P) + t_neighbours + t_write) / steps_per_sample
    + t_rebuild * rebuilds / steps     migration + halo + neighbour list

Measured here: t_force, t_halo, t_neighbours and t_write on 2 ranks (bench_mpi_phases
--sync --out), t_write also on 4 ranks (oversubscribed), t_probe_home
(bench_kernels BM_ProbeSampleHomeLayers, independent of L), and the raw MPI costs on 2
ranks (bench_mpi_phases --collectives). The collectives at P ranks are modelled, each
with a lower bound (log-depth algorithm, ceil(log2 P) rounds) and an upper bound (twice
that: reduce-scatter + allgather, or a slower algorithm choice; the linear P - 1 rounds
for the all_to_all of a rebuild), with this machine's constants or an assumed cluster
network (--alpha / --beta; assumptions, not measurements). The write is taken as the
range of what 2 and 4 ranks measured per sample: an assumption that a parallel file
system keeps the per-rank cost of a collective write constant, which this machine
(one page cache) cannot test.

  /usr/bin/python3 scripts/bench_weak_scaling.py \\
      --phases2 DIR/phases_2ranks_*.json --phases4 DIR/phases_4ranks_*.json \\
      --collectives DIR/collectives_2ranks_*.json --kernels DIR/bench_kernels.json \\
      [--scale 100] [--alpha 2e-6] [--beta 10e9]

Each --phases*/--collectives file is bench_mpi_phases output (the last line starting
with '{' is read); several files give the median of every number. The model of the old
per-sample path (Allgatherv of every layer, rank-0 append) is in git history before this
change; its output is benchmarks/measurements/2026-12-13-d6d2406/bench_weak_scaling.txt.
"""

import argparse
import json
import math
import statistics
import sys


def kernel_medians(path):
    """Google Benchmark JSON -> {run_name: median real_time in seconds}."""
    with open(path) as f:
        data = json.load(f)
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    runs = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        runs.setdefault(name, []).append(b["real_time"] * scale[b["time_unit"]])
    return {k: statistics.median(v) for k, v in runs.items()}


def find(kernels, name, default=None):
    """The run called name, or name/<options> (e.g. /min_time:0.200)."""
    hits = [v for k, v in kernels.items() if k == name or k.startswith(name + "/")]
    if hits:
        return hits[0]
    if default is None:
        raise SystemExit(f"no kernel benchmark {name} in the JSON")
    return default


def load_runs(paths):
    """bench_mpi_phases outputs -> median of every numeric leaf, and the list of runs."""
    runs = []
    for p in paths:
        with open(p) as f:
            runs.append(json.loads([ln for ln in f if ln.startswith("{")][-1]))

    def merge(objs):
        first = objs[0]
        if isinstance(first, dict):
            return {k: merge([o[k] for o in objs]) for k in first}
        if isinstance(first, (int, float)) and not isinstance(first, bool):
            return statistics.median(objs)
        return first

    return merge(runs), runs


def write_per_sample(run):
    """The collective write's share per sample: run()'s per-sample path minus sample()."""
    iso = run["isolated_per_call_s"]
    if "sample_buffered_and_written" not in iso:
        raise SystemExit("bench_mpi_phases was run without --out FILE")
    return max(iso["sample_buffered_and_written"] - iso["sample"], 0.0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--phases2", nargs="+", required=True,
                    help="bench_mpi_phases 4x4x200 on 2 ranks, --sync --out FILE")
    ap.add_argument("--phases4", nargs="*", default=[],
                    help="bench_mpi_phases 4x4x400 on 4 ranks, --out FILE (oversubscribed)")
    ap.add_argument("--collectives", nargs="+", required=True,
                    help="bench_mpi_phases --collectives on 2 ranks")
    ap.add_argument("--kernels", required=True, help="JSON of bench_kernels.sh")
    ap.add_argument("--scale", type=int, default=100, help="bar length and ranks factor")
    ap.add_argument("--alpha", type=float, default=2.0e-6,
                    help="assumed cluster latency per message [s] (not measured)")
    ap.add_argument("--beta", type=float, default=10.0e9,
                    help="assumed cluster bandwidth per link [bytes/s] (not measured)")
    ap.add_argument("--kernel-speedups", default="3,10",
                    help="also show the efficiency if the force pass were this much faster")
    args = ap.parse_args()

    two, two_runs = load_runs(args.phases2)
    coll, _ = load_runs(args.collectives)
    four_runs = load_runs(args.phases4)[1] if args.phases4 else []
    k = kernel_medians(args.kernels)

    P = 2 * args.scale
    L = 200 * args.scale
    per_sample = two["steps_per_sample"]
    lg = math.ceil(math.log2(P))
    reduce_bytes = 148 * 8          # the sample's one Allreduce of 148 int64

    probe_200 = find(k, "BM_ProbeSampleHomeLayers/200")
    probe_L = find(k, f"BM_ProbeSampleHomeLayers/{L}", probe_200)

    # Per rank: 1600 particles, 100 layers. On this shared machine one core is at times
    # slower than the other with identical slabs, so the faster rank's compute is the
    # code's cost. Compute includes sample()'s local work (once per steps_per_sample).
    compute = statistics.median(r["compute_per_step_min_s"] for r in two_runs)
    compute_slow = statistics.median(r["compute_per_step_max_s"] for r in two_runs)
    t_force = compute - probe_200 / per_sample
    iso = two["isolated_per_call_s"]
    halo2 = iso["update_halo"]
    rebuild_local = iso["neighbor_build"]
    builds, steps = two["neighbor_builds"], two["steps"]

    # MPI constants of this machine (2 ranks, shared memory): one round of each.
    a_here = coll["allreduce_1_double_s"]
    reduce_here = coll["allreduce_148_int64_s"]
    pair_here = coll["halo_exchange_16x9_doubles_s"]
    # home_layer_sums on 2 ranks = the reduction + what does not depend on P: sorting the
    # rows into home / up / down, the home sums (also in the probe kernel, so counted
    # twice: conservative) and the exchange of counts (and strays) with the 2 z neighbours.
    neighbours_here = max(iso["sample_layer_sums"] - reduce_here, 0.0)

    w2 = statistics.median(write_per_sample(r) for r in two_runs)
    w4 = statistics.median(write_per_sample(r) for r in four_runs) if four_runs else w2
    write_lo, write_hi = min(w2, w4), max(w2, w4)

    def scenario(alpha, beta, halo, reduce_round, neighbours):
        t = {}  # (lower, upper) per term, seconds per step
        t["force + integration (measured, 2 ranks)"] = (t_force, t_force)
        t["update_halo, 2 neighbours"] = (halo, 2 * halo)
        t["max_all (Allreduce of 1 double, every step)"] = (lg * alpha, 2 * lg * alpha)
        probe = probe_L / per_sample
        t[f"probe work of the 100 home layers (measured, /{per_sample})"] = (probe, probe)
        red = lg * reduce_round / per_sample
        t[f"sample's Allreduce of 148 int64 (/{per_sample})"] = (red, 2 * red)
        t[f"home_layer_sums besides the Allreduce: rows sorted, strays to the 2 z neighbours (/{per_sample})"] = (
            neighbours[0] / per_sample, neighbours[1] / per_sample)
        t[f"collective write, batch share per sample (measured 2-4 ranks, /{per_sample})"] = (
            write_lo / per_sample, write_hi / per_sample)
        a2a_lo, a2a_hi = 2 * lg * alpha, 2 * (P - 1) * alpha   # Alltoall + Alltoallv
        reb = builds / steps
        t[f"rebuild: {builds:.0f} in {steps} steps (7 all_to_all + list)"] = (
            reb * (7 * a2a_lo + rebuild_local), reb * (7 * a2a_hi + rebuild_local))
        return t

    # Reference: 4x4x200 on 2 ranks, the same work per rank, from the measured pieces.
    ideal = (compute + halo2 + iso["max_all"] + (iso["sample_layer_sums"] + w2) / per_sample)

    print(f"# Weak scaling estimate: 4x4x{L} ({16 * L} particles) on {P} ranks, "
          f"{16 * L // P} particles and {L // P} layers per rank, sample every {per_sample} steps")
    print()
    print(f"measured (2 ranks, 4x4x200, --sync, {len(two_runs)} runs, medians): step loop "
          f"{two['seconds_per_step'] * 1e6:.1f} us/step, compute of the faster rank "
          f"{compute * 1e6:.1f} us/step (slower rank {compute_slow * 1e6:.1f}); update_halo "
          f"{halo2 * 1e6:.2f} us; max_all {iso['max_all'] * 1e6:.2f} us; sample "
          f"{iso['sample'] * 1e6:.1f} us, of which home_layer_sums "
          f"{iso['sample_layer_sums'] * 1e6:.1f} us; collective write "
          f"{w2 * 1e6:.1f} us/sample ({two['isolated_per_call_s'].get('samples_per_gather', 0):.0f} "
          f"samples per batch); neighbour builds {builds:.0f} in {steps} steps, list build "
          f"{rebuild_local * 1e3:.2f} ms")
    if four_runs:
        f4 = load_runs(args.phases4)[0]
        print(f"measured (4 ranks on 2 cores, 4x4x{f4['layers']}, {len(four_runs)} runs): "
              f"collective write {w4 * 1e6:.1f} us/sample (per run: "
              + ", ".join(f"{write_per_sample(r) * 1e6:.1f}" for r in four_runs) + ")")
    print(f"measured kernel: probe of the 1600-particle slab's 100 home layers, L=200 "
          f"{probe_200 * 1e6:.1f} us, L={L} {probe_L * 1e6:.1f} us")
    print(f"MPI here (2 ranks): Allreduce of 1 double {a_here * 1e6:.2f} us, of 148 int64 "
          f"{reduce_here * 1e6:.2f} us, neighbour pair exchange {pair_here * 1e6:.2f} us; "
          f"strays (home_layer_sums - Allreduce) {neighbours_here * 1e6:.2f} us")
    print()
    net_round = args.alpha + reduce_bytes / args.beta
    scen = {
        "this machine's MPI constants": scenario(
            a_here, None, halo2, reduce_here, (neighbours_here, neighbours_here + pair_here)),
        f"assumed network alpha={args.alpha * 1e6:.1f} us, beta={args.beta / 1e9:.0f} GB/s":
            scenario(args.alpha, args.beta, halo2 - a_here + args.alpha, net_round,
                     (neighbours_here + args.alpha, neighbours_here + 2 * args.alpha)),
    }
    names = list(next(iter(scen.values())).keys())
    head = " | ".join(f"{s} [us/step]" for s in scen)
    print(f"| term | {head} |")
    print("|---|" + "---|" * len(scen))
    for n in names:
        cells = " | ".join(f"{v[n][0] * 1e6:.1f} - {v[n][1] * 1e6:.1f}" for v in scen.values())
        print(f"| {n} | {cells} |")
    totals = {s: (sum(v[0] for v in t.values()), sum(v[1] for v in t.values()))
              for s, t in scen.items()}
    print("| **total per step** | " + " | ".join(
        f"**{lo * 1e6:.1f} - {hi * 1e6:.1f}**" for lo, hi in totals.values()) + " |")
    print("| **weak-scaling efficiency** (4x4x200 on 2 ranks: "
          f"{ideal * 1e6:.1f} us/step) | " + " | ".join(
              f"**{ideal / hi:.0%} - {ideal / lo:.0%}**" for lo, hi in totals.values()) + " |")
    for f in [float(x) for x in args.kernel_speedups.split(",") if x]:
        saved = t_force * (1 - 1 / f)
        cells = [f"{(ideal - saved) / (hi - saved):.0%} - {(ideal - saved) / (lo - saved):.0%}"
                 for lo, hi in totals.values()]
        print(f"| efficiency if the force pass were {f:g}x faster | " + " | ".join(cells) + " |")
    # Without the collective write on either side (what the communication alone costs).
    wname = next(n for n in names if n.startswith("collective write"))
    ref = ideal - w2 / per_sample
    cells = [f"{ref / (hi - t[wname][1]):.0%} - {ref / (lo - t[wname][0]):.0%}"
             for (lo, hi), t in zip(totals.values(), scen.values())]
    print("| efficiency without the write on either side | " + " | ".join(cells) + " |")
    print()
    for s, t in scen.items():
        comm = {n: v for n, v in t.items() if not n.startswith("force")}
        ranked = sorted(comm, key=lambda n: comm[n][1], reverse=True)
        print(f"{s}: largest non-compute terms (upper bound): " + "; ".join(
            f"{n} {comm[n][0] * 1e6:.1f} - {comm[n][1] * 1e6:.1f} us/step" for n in ranked[:3]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
