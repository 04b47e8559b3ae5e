#!/usr/bin/env python3
"""The scaling model of docs/performance.md ("Scaling from measured per-rank costs").

Reads the run files of scripts/measure_comm_scaling.sh (WORK/*.h5), prints what they
measured per rank (messages and bytes per step, per rebuild and per sample, from
/perf/communication; compute per particle-step from the one-rank runs' /perf/timing) and
prices weak and strong scaling to 1000 ranks and 1e9 particles with an alpha-beta network
model:

    T(P) = (n + g) c + t_halo + t_allreduce(P) + r (t_rebuild + t_allreduce(P))
           + (t_allreduce148(P) + t_strays) / s

n = N / P particles per rank, g its ghosts (counted as whole particles: an upper bound of
the pair work done twice at slab faces), c the compute per particle-step, r the rebuilds
per step (the dense bar's and the loose gas's measured rates, two scenarios),
s the steps per sample; a point-to-point message costs alpha + bytes / beta, a small
Allreduce 2 ceil(log2 P) (alpha + bytes / beta). The halo and the rebuild messages scale with the
cross-section (particles per layer), measured at 4x4 and 8x8. The run file's writes are
left out (they depend on the file system; see the text).

usage: comm_scaling_model.py WORK [--alpha S] [--beta B/s] [--cross-section A]
                             [--compute-ns C] [--json]
"""
import argparse
import json
import math
import pathlib
import sys

import h5py


def perf(path):
    with h5py.File(path, "r") as f:
        p = f["perf"]
        c = p["communication"]
        traffic = {
            name.decode() if isinstance(name, bytes) else str(name): {
                k: int(c[k][i]) for k in ("messages_sum", "messages_max", "bytes_sum", "bytes_max")
            }
            for i, name in enumerate(c["exchange"][()])
        }
        timing = p["timing"]
        phases = [n.decode() if isinstance(n, bytes) else str(n) for n in timing["phase"][()]]
        seconds = dict(zip(phases, timing["avg_seconds"][()]))
        return {
            "ranks": int(f.attrs["mpi_ranks"]),
            "steps": int(p.attrs["steps"]),
            "particles": int(p.attrs["particles"]),
            "samples": int(f["signals/time"].shape[0]),
            "layers": int(f["signals/layer_z"].shape[0]),
            "counts": {k: int(v) for k, v in c.attrs.items()},
            "traffic": traffic,
            "seconds": seconds,
        }


def per_rank(run):
    """Messages and bytes per rank: per step (halo), per rebuild, per layer reduction."""
    P, t, counts = run["ranks"], run["traffic"], run["counts"]
    rebuilds = max(counts["rebuilds"], 1)
    reductions = max(counts["layer_reductions"], 1)
    return {
        "halo_msgs_per_step": t["halo_update"]["messages_sum"] / (run["steps"] * P),
        "halo_bytes_per_step": t["halo_update"]["bytes_sum"] / (run["steps"] * P),
        "halo_bytes_per_step_max": t["halo_update"]["bytes_max"] / run["steps"],
        "rebuilds_per_step": counts["rebuilds"] / run["steps"],
        "rebuild_msgs": t["rebuild"]["messages_sum"] / (rebuilds * P),
        "rebuild_bytes": t["rebuild"]["bytes_sum"] / (rebuilds * P),
        "rebuild_bytes_max": t["rebuild"]["bytes_max"] / rebuilds,
        "stray_msgs_per_reduction": t["neighbour_exchange"]["messages_sum"] / (reductions * P),
        "stray_bytes_per_reduction": t["neighbour_exchange"]["bytes_sum"] / (reductions * P),
        "general_exchanges": counts["general_migrations"] + counts["general_halo_rebuilds"]
        + counts["general_layer_reductions"],
        "general_bytes": t["general"]["bytes_sum"],
    }


def compute_per_particle_step(run):
    s = run["seconds"]
    return (s["total"] - s.get("output", 0.0)) / (run["particles"] * run["steps"])


def allreduce(P, alpha):
    return 0.0 if P == 1 else 2 * math.ceil(math.log2(P)) * alpha


def model(P, n, c, m, alpha, beta, steps_per_sample):
    """Seconds per step of one rank holding n particles of a P-rank run; m: per-rank
    message costs at the cross-section of the run."""
    if P == 1:
        return n * c, {}
    p2p = lambda msgs, nbytes: msgs * alpha + nbytes / beta
    terms = {
        "compute": n * c,
        "ghosts": m["ghosts"] * c,
        "halo": p2p(m["halo_msgs"], m["halo_bytes"]),
        "max_all": allreduce(P, alpha),
        "rebuild": m["rebuilds_per_step"] * (p2p(m["rebuild_msgs"], m["rebuild_bytes"])
                                             + allreduce(P, alpha)),
        # the sample's one Allreduce of 148 int64 and its strays to the two neighbours
        "sample": (allreduce(P, alpha + 148 * 8 / beta) + p2p(m["stray_msgs"], m["stray_bytes"]))
        / steps_per_sample,
    }
    return sum(terms.values()), terms


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("work")
    ap.add_argument("--alpha", type=float, default=2e-6, help="latency per message [s]")
    ap.add_argument("--beta", type=float, default=10e9, help="bandwidth per rank [B/s]")
    ap.add_argument("--cross-section", type=int, default=1024,
                    help="particles per layer of the modelled bar (32x32 = 1024)")
    ap.add_argument("--compute-ns", type=float, default=None,
                    help="compute per particle-step [ns] instead of the measured one")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    work = pathlib.Path(a.work)
    runs = {p.stem: perf(p) for p in sorted(work.glob("*.h5"))}
    if not runs:
        sys.exit(f"no run files in {work}")
    rows = {name: per_rank(r) for name, r in runs.items()}
    print("measured per rank (means over the ranks):")
    print(f"{'run':16} {'P':>3} {'parts':>6} {'steps':>5} {'halo B/step':>11} {'msg/step':>8} "
          f"{'rebuild/step':>12} {'B/rebuild':>10} {'msg/rebuild':>11} {'B/reduction':>11} "
          f"{'general':>7}")
    for name, r in runs.items():
        m = rows[name]
        print(f"{name:16} {r['ranks']:3d} {r['particles']:6d} {r['steps']:5d} "
              f"{m['halo_bytes_per_step']:11.0f} {m['halo_msgs_per_step']:8.2f} "
              f"{m['rebuilds_per_step']:12.4f} {m['rebuild_bytes']:10.0f} {m['rebuild_msgs']:11.2f} "
              f"{m['stray_bytes_per_reduction']:11.1f} {m['general_exchanges']:7d}")
    ones = [r for r in runs.values() if r["ranks"] == 1 and r["particles"] >= 10000]
    c = min(compute_per_particle_step(r) for r in ones)
    print(f"compute per particle-step (1 rank, >= 10000 particles, fastest): {c * 1e9:.1f} ns")
    if a.compute_ns is not None:
        c = a.compute_ns * 1e-9
        print(f"the model uses {a.compute_ns:g} ns instead")
    # Halo and rebuild volumes per particle of the cross-section (4x4 = 16, 8x8 = 64),
    # from the 16-rank dense run and the 8-rank 8x8 run; rebuilds from the gas.
    d16, d8x8, gas = rows["weak_4x4_p16"], rows["weak_8x8_p8"], rows["gas_p16"]
    halo_per_area = {16: d16["halo_bytes_per_step"] / 16, 64: d8x8["halo_bytes_per_step"] / 64}
    print(f"halo bytes per step and cross-section particle: 4x4 {halo_per_area[16]:.1f}, "
          f"8x8 {halo_per_area[64]:.1f}")
    A = a.cross_section
    gas_area = runs["gas_p16"]["particles"] / runs["gas_p16"]["layers"]
    m = {
        "halo_msgs": d16["halo_msgs_per_step"],
        "halo_bytes": halo_per_area[64] * A,
        "rebuild_msgs": gas["rebuild_msgs"],
        "rebuild_bytes": gas["rebuild_bytes"] / gas_area * A,
        "stray_msgs": d16["stray_msgs_per_reduction"],
        "stray_bytes": max(d16["stray_bytes_per_reduction"], gas["stray_bytes_per_reduction"])
        / 16 * A,
        # a ghost is 9 doubles (72 B) per update; each rank receives about what it sends
        "ghosts": halo_per_area[64] * A / 72.0,
    }
    print(f"ghosts per rank at {A} particles per layer: {m['ghosts']:.0f} "
          f"({m['ghosts'] / A:.2f} layers)")
    sps = runs["weak_4x4_p16"]["steps"] / max(runs["weak_4x4_p16"]["samples"] - 1, 1)
    out = {"alpha": a.alpha, "beta": a.beta, "cross_section": A, "compute_s": c,
           "per_rank_messages": m, "steps_per_sample": sps, "scenarios": {}}
    for scenario, rate in (("dense bar", d16["rebuilds_per_step"]),
                           ("loose gas", gas["rebuilds_per_step"])):
        m["rebuilds_per_step"] = rate
        out["scenarios"][scenario] = result = {"rebuilds_per_step": rate, "weak": [], "strong": []}
        print(f"\nmodel, {scenario}: alpha {a.alpha:g} s, beta {a.beta:g} B/s, {A} particles "
              f"per layer, {rate:.4f} rebuilds per step, a sample every {sps:g} steps")
        print("weak scaling, 1e6 particles per rank:")
        t1, _ = model(1, 1e6, c, m, a.alpha, a.beta, sps)
        for P in (1, 10, 100, 1000):
            t, terms = model(P, 1e6, c, m, a.alpha, a.beta, sps)
            comm = {k: v for k, v in terms.items() if k != "compute"}
            result["weak"].append({"ranks": P, "seconds_per_step": t, "efficiency": t1 / t,
                                   "terms": terms})
            print(f"  P {P:5d}: {t * 1e3:9.3f} ms/step, efficiency {100 * t1 / t:6.2f} %"
                  + "".join(f", {k} {v * 1e6:.1f} us" for k, v in comm.items()))
        print("strong scaling, 1e9 particles (efficiency against 100 ranks):")
        base = None
        for P in (100, 1000, 10000, 100000):
            n = 1e9 / P
            t, terms = model(P, n, c, m, a.alpha, a.beta, sps)
            base = base or (P, t)
            eff = base[1] * base[0] / (t * P)
            result["strong"].append({"ranks": P, "particles_per_rank": n, "seconds_per_step": t,
                                     "efficiency_vs_100": eff, "terms": terms})
            comm = terms["halo"] + terms["max_all"] + terms["rebuild"] + terms["sample"]
            print(f"  P {P:6d}: {n:9.0f} per rank ({n / A:7.1f} layers), {t * 1e3:9.4f} ms/step, "
                  f"efficiency {100 * eff:6.2f} %, ghosts {terms['ghosts'] * 1e6:.0f} us, "
                  f"communication {comm * 1e6:.0f} us")
    if a.json:
        print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
