#!/usr/bin/python3
"""Weak scaling on paper (docs/performance.md): a bar 100x longer on 100x the ranks.

Reads what scripts/bench_vs_lammps.sh (section "phases", bench_mpi_phases) and
scripts/bench_kernels.sh (JSON) measured and prices one step of a 4x4x(200*k) bar on
2*k ranks (default k = 100: 4x4x20000 = 320,000 particles on 200 ranks, the same 1600
particles and 100 layers per rank as 4x4x200 on 2 ranks):

  T = t_force                                  compute, measured on 2 ranks (per rank)
    + t_halo                                   update_halo, 2 neighbours
    + t_max_all                                neighbour-list staleness check, every step
    + (t_probe(L) + t_sum_all + t_layer_comm(P, L) + t_write(L)) / steps_per_sample
    + t_rebuild * rebuilds / steps             migration + halo + neighbour list

t_force, t_halo (2 ranks), t_probe(L) (LayerProbe::sample of one slab of 1600
particles in an L-layer bar, serial) and t_write(L) (RunFileWriter::append_sample on
rank 0) are measured; the collectives at P ranks are modelled from MPI costs measured on
2 ranks here (scenario "this machine": alpha = one Allreduce round, beta from the
Allgatherv slope) or from an assumed cluster network (--alpha / --beta: latency per
message and bandwidth per link; assumptions, not measurements). Each collective is given
a lower bound (log-depth algorithms: recursive doubling, Bruck) and an upper bound
(linear algorithms: pairwise exchange, ring), so the result is a range.

  /usr/bin/python3 scripts/bench_weak_scaling.py --results WORKDIR/results.json \
      --kernels /tmp/granwave-kernels-*.json [--scale 100] [--alpha 2e-6] [--beta 10e9]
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


def find(kernels, prefix):
    hits = [v for k, v in kernels.items() if k == prefix or k.startswith(prefix + "/")]
    if not hits:
        raise SystemExit(f"no kernel benchmark {prefix}* in the JSON")
    return hits[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", required=True, help="results.json of bench_vs_lammps.sh")
    ap.add_argument("--kernels", required=True, help="JSON of bench_kernels.sh")
    ap.add_argument("--scale", type=int, default=100, help="bar length and ranks factor")
    ap.add_argument("--alpha", type=float, default=2.0e-6,
                    help="assumed cluster latency per message [s] (not measured)")
    ap.add_argument("--beta", type=float, default=10.0e9,
                    help="assumed cluster bandwidth per link [bytes/s] (not measured)")
    ap.add_argument("--kernel-speedups", default="3,10",
                    help="also show the efficiency if the force pass were this much faster")
    args = ap.parse_args()

    with open(args.results) as f:
        res = json.load(f)
    ph = res["phases"]
    k = kernel_medians(args.kernels)
    two = ph["4x4x200_2ranks_sync"]
    coll = ph["collectives_2ranks"]

    P = 2 * args.scale
    L = 200 * args.scale
    width = 18                      # doubles per layer row in layer_sums
    n_bytes = L * width * 8         # allgathered to every rank per sample
    per_sample = two["steps_per_sample"]
    lg = math.ceil(math.log2(P))

    probe_200 = find(k, "BM_ProbeSample/200")
    probe_L = find(k, f"BM_ProbeSample/{L}") if L == 20000 else None
    if probe_L is None:
        raise SystemExit("BM_ProbeSample is measured for L = 20000 only (use --scale 100)")
    write_L_lo = find(k, f"BM_AppendSample/{L}/0")
    write_L_hi = find(k, f"BM_AppendSample/{L}/1")

    # Measured on 2 ranks (per rank: 1600 particles, 100 layers). Both ranks do the same
    # work; on this shared machine one core is at times slower than the other (per-rank
    # compute differs by up to 1.5x with identical slabs, and 1-rank runs of 3200 particles
    # take twice the faster rank's time), so the faster rank's compute is the code's cost.
    # Median over the rounds of the faster rank.
    compute = statistics.median(r["compute_per_step_min_s"] for r in two["repetitions"])
    compute_slow = statistics.median(r["compute_per_step_max_s"] for r in two["repetitions"])
    serial = ph.get("4x4x200_1rank")
    t_force = compute - probe_200 / per_sample        # minus the probe's local work
    iso = two["isolated_per_call_s"]
    halo2 = iso["update_halo"]
    rebuild_local = iso["neighbor_build"]
    builds = two["neighbor_builds"]
    steps = two["steps"]

    # MPI constants of this machine (2 ranks, shared memory).
    a_here = coll["allreduce_1_double_s"]
    ag = coll["allgatherv_layer_sums_s"]
    big, small = max(ag, key=int), min(ag, key=int)
    recv_big, recv_small = int(big) * width * 8 / 2, int(small) * width * 8 / 2
    b_here = (recv_big - recv_small) / (ag[big] - ag[small])

    def scenario(alpha, beta, halo):
        # (lower, upper) per term
        t = {}
        t["force + integration (measured, 2 ranks)"] = (t_force, t_force)
        t["update_halo, 2 neighbours"] = (halo, 2 * halo)
        t["max_all (Allreduce, every step)"] = (lg * alpha, 2 * lg * alpha)
        probe = probe_L / per_sample
        t[f"probe local work, O(L) (measured, /{per_sample})"] = (probe, probe)
        sum_all = lg * alpha / per_sample
        t[f"sum_all (Allreduce of 4 ints, /{per_sample})"] = (sum_all, 2 * sum_all)
        # layer_sums: 2 x all_to_all (Alltoall of counts + Alltoallv) + Allgatherv.
        a2a_lo, a2a_hi = 2 * (lg * alpha + lg * alpha), 2 * ((P - 1) * alpha + (P - 1) * alpha)
        ag_lo = lg * alpha + n_bytes * (P - 1) / P / beta
        ag_hi = (P - 1) * alpha + n_bytes * (P - 1) / P / beta
        t[f"layer_sums: 2 all_to_all (/{per_sample})"] = (a2a_lo / per_sample, a2a_hi / per_sample)
        t[f"layer_sums: Allgatherv of {n_bytes / 1e6:.2f} MB (/{per_sample})"] = (
            ag_lo / per_sample, ag_hi / per_sample)
        t[f"rank-0 HDF5 append of L={L} (measured, /{per_sample})"] = (
            write_L_lo / per_sample, write_L_hi / per_sample)
        mig_lo, mig_hi = 7 * a2a_lo / 2, 7 * a2a_hi / 2
        reb = builds / steps
        t[f"rebuild: {builds:.0f} in {steps} steps (migration 7 all_to_all + list)"] = (
            reb * (mig_lo + rebuild_local), reb * (mig_hi + rebuild_local))
        return t

    # Reference: 4x4x200 on 2 ranks (the same work per rank) priced the same way, from
    # the measured pieces: compute, halo, max_all, and per sample the layer sums (measured
    # on 2 ranks), sum_all and rank 0's append of 200 layers. Efficiency = reference / T.
    write_200 = find(k, "BM_AppendSample/200/0")
    ideal = (compute + halo2 + iso["max_all"]
             + (iso["sample_layer_sums"] + iso["sample_sum_all"] + write_200) / per_sample)
    print(f"# Weak scaling estimate: 4x4x{L} ({16 * L} particles) on {P} ranks, "
          f"{16 * L // P} particles and {L // P} layers per rank, sample every {per_sample} steps")
    print()
    if serial:
        print(f"measured (1 rank, 4x4x200): compute {serial['compute_per_step_max_s'] * 1e6:.1f} "
              f"us/step for 3200 particles")
    print(f"measured (2 ranks, 4x4x200): step loop {two['seconds_per_step'] * 1e6:.1f} us/step, "
          f"compute of the faster rank {compute * 1e6:.1f} us/step (slower rank "
          f"{compute_slow * 1e6:.1f}), of which "
          f"probe local work {probe_200 / per_sample * 1e6:.1f} us/step; update_halo "
          f"{halo2 * 1e6:.2f} us; neighbour builds {builds:.0f} in {steps} steps; "
          f"list build {rebuild_local * 1e3:.2f} ms")
    print(f"measured kernels: probe sample of a 1600-particle slab, L=200 {probe_200 * 1e6:.1f} us, "
          f"L={L} {probe_L * 1e6:.1f} us; rank-0 append L={L}: {write_L_lo * 1e6:.0f} us "
          f"(no flush) - {write_L_hi * 1e6:.0f} us (flush each sample)")
    print(f"measured layer_sums on 2 ranks (200 layers): {iso['sample_layer_sums'] * 1e6:.1f} us "
          f"per sample")
    print(f"MPI here (2 ranks): alpha = {a_here * 1e6:.2f} us (Allreduce of one double), "
          f"beta = {b_here / 1e9:.1f} GB/s (Allgatherv slope {small}->{big} layers)")
    print()
    scen = {
        "this machine's MPI constants": scenario(a_here, b_here, halo2),
        f"assumed network alpha={args.alpha * 1e6:.1f} us, beta={args.beta / 1e9:.0f} GB/s":
            scenario(args.alpha, args.beta, halo2 - a_here + args.alpha),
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
        cells = []
        for lo, hi in totals.values():
            ref = ideal - saved
            cells.append(f"{ref / (hi - saved):.0%} - {ref / (lo - saved):.0%}")
        print(f"| efficiency if the force pass were {f:g}x faster | " + " | ".join(cells) + " |")
    # What-if: layer sums stay on their home ranks (no all_to_all, no Allgatherv, no O(L)
    # means on every rank) and every rank appends its own layers (parallel HDF5), priced as
    # the 200-layer append and probe measured here.
    cells = []
    for t in scen.values():
        keep = [n for n in t if n.startswith(("force", "update_halo", "max_all", "sum_all",
                                              "rebuild"))]
        lo = sum(t[n][0] for n in keep) + (probe_200 + write_200) / per_sample
        hi = sum(t[n][1] for n in keep) + (probe_200 + write_200) / per_sample
        cells.append(f"{ideal / hi:.0%} - {ideal / lo:.0%}")
    print("| efficiency with home-rank layer sums and per-rank (parallel) writes | "
          + " | ".join(cells) + " |")
    print()
    for s, t in scen.items():
        comm = {n: v for n, v in t.items() if not n.startswith("force")}
        worst = max(comm, key=lambda n: comm[n][1])
        print(f"{s}: largest non-compute term: {worst} "
              f"({comm[worst][0] * 1e6:.1f} - {comm[worst][1] * 1e6:.1f} us/step)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
