#!/usr/bin/python3
"""granwave against LAMMPS, whole runs, side by side (docs/performance.md).

1. One core each, same packing, same step count, per-layer recording on in both:
   granwave on inputs/fcc_p_wave.toml and inputs/fcc_p_wave_kt02.toml as shipped, LAMMPS
   (benchmarks/lammps/p_wave_bench.in) with gran/hooke (frictionless) and
   gran/hooke/history (frictional) on the packing of granwave's own run file. granwave's
   speed is the /perf attribute particle_steps_per_second of its run file (the step
   loop, recording and writing included); LAMMPS's is atoms * steps / "Loop time".
   Repetitions are interleaved (granwave, LAMMPS, granwave, ...); medians and the ratio
   of the medians are printed. --simd-targets runs granwave's pairs once per force-pass
   SIMD target (GRANWAVE_SIMD=NAME; "all": every target granwave --version says this CPU
   runs), each against its own LAMMPS run.
2. --mpi: granwave on an 8x8x800 bar, mpirun -n 1 against -n 2 (interleaved), medians
   and the speed-up; --lammps-mpi adds LAMMPS 1 and 2 ranks on the same packing.
3. --phases BIN: bench_mpi_phases (benchmarks/) for the weak-scaling estimate: per-step
   compute and communicator phases on 1 and 2 ranks, and the per-sample layer sums of a
   20000-layer bar on 2 ranks.

Everything measured is also written to WORKDIR/results.json. Run with Debian's
/usr/bin/python3 (h5py, numpy). The wrapper scripts/bench_vs_lammps.sh sets the
environment (Open MPI as root, OMP_NUM_THREADS=1) and freezes the binaries first.
"""

import argparse
import copy
import json
import os
import re
import statistics
import subprocess
import sys
import time

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests", "crosscheck"))
import lammps_crosscheck as xc  # noqa: E402  (the cross-check's run-file reader and data-file writer)

LAMMPS_INPUT = os.path.join(ROOT, "benchmarks", "lammps", "p_wave_bench.in")
CASES = {
    "frictionless": {"input": "inputs/fcc_p_wave.toml", "pair": "gran/hooke"},
    "frictional": {"input": "inputs/fcc_p_wave_kt02.toml", "pair": "gran/hooke/history"},
}
LOOP_RE = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


def cpu_busy_seconds():
    """CPU seconds spent busy on all cores since boot (/proc/stat)."""
    with open("/proc/stat") as f:
        v = [int(x) for x in f.readline().split()[1:]]
    return (sum(v) - v[3] - v[4]) / os.sysconf("SC_CLK_TCK")


LAST = {"others_cores": 0.0}


def sh(cmd, log_path, env=None):
    """Runs cmd; also records in LAST["others_cores"] how many cores other work kept busy
    on average meanwhile (all busy CPU time minus our children's, over the wall time)."""
    t0, b0, c0 = time.monotonic(), cpu_busy_seconds(), os.times()
    with open(log_path, "w") as log:
        proc = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
    wall = time.monotonic() - t0
    c1 = os.times()
    ours = (c1.children_user + c1.children_system) - (c0.children_user + c0.children_system)
    LAST["others_cores"] = max(0.0, (cpu_busy_seconds() - b0 - ours) / max(wall, 1e-9))
    if proc.returncode != 0:
        with open(log_path) as log:
            tail = "".join(log.readlines()[-20:])
        raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}), log {log_path}:\n{tail}")
    return wall


def loadavg():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def busy_cores(seconds=1.0):
    """CPU cores busy with other work over `seconds` (from /proc/stat; we are idle)."""
    def read():
        with open("/proc/stat") as f:
            v = [int(x) for x in f.readline().split()[1:]]
        idle = v[3] + v[4]
        return sum(v) - idle, sum(v)
    b0, t0 = read()
    time.sleep(seconds)
    b1, t1 = read()
    ncpu = os.cpu_count() or 1
    return ncpu * (b1 - b0) / max(1, t1 - t0)


QUIET = {"threshold": None, "timeout": 0.0, "max_others": None, "retries": 0}


def measured_pair(run_a, run_b, label):
    """Runs a then b (each after wait_quiet); with --max-others, repeats the pair (up to
    --retries times) while other work kept more cores busy than that during either run.
    Returns (a, b, rejected attempts)."""
    rejected = []
    for attempt in range(1 + QUIET["retries"]):
        wait_quiet()
        a = run_a()
        wait_quiet()
        b = run_b()
        worst = max(a["others_cores"], b["others_cores"])
        if QUIET["max_others"] is None or worst <= QUIET["max_others"]:
            return a, b, rejected
        rejected.append({"a": a, "b": b})
        print(f"    ({label}: other work kept {worst:.2f} cores busy meanwhile; "
              f"{'repeating' if attempt < QUIET['retries'] else 'keeping'} the pair)", flush=True)
    return a, b, rejected


def wait_quiet():
    """With --quiet-below X: waits (up to --quiet-timeout s) until other work keeps fewer
    than X cores busy; returns the busy cores seen last (recorded with each run)."""
    busy = busy_cores()
    if QUIET["threshold"] is None:
        return busy
    t0 = time.monotonic()
    while busy > QUIET["threshold"] and time.monotonic() - t0 < QUIET["timeout"]:
        time.sleep(4.0)
        busy = busy_cores()
    return busy


def mpirun(n):
    cmd = ["mpirun", "-n", str(n)]
    if n > 2:
        cmd.append("--oversubscribe")
    return cmd


# ---------------------------------------------------------------- granwave


def simd_targets(args):
    """The force-pass targets granwave --version says this CPU runs, best first."""
    text = subprocess.run([args.granwave, "--version"], capture_output=True, text=True,
                          check=True).stdout
    m = re.search(r"^SIMD: .*; this CPU runs (.*); compiled", text, re.M)
    if not m:
        raise RuntimeError("granwave --version names no SIMD targets")
    return m.group(1).split()


def granwave_run(args, input_path, out, log, overrides=(), ranks=None, simd=None):
    cmd = [args.granwave, "run", input_path, "--out", out]
    for o in overrides:
        cmd += ["--set", o]
    if ranks is not None:
        cmd = mpirun(ranks) + cmd
    if os.path.exists(out):
        os.remove(out)
    env = None
    if simd is not None:
        env = dict(os.environ, GRANWAVE_SIMD=simd)
        if ranks is not None:  # mpirun passes it on with -x
            cmd[len(mpirun(ranks)):len(mpirun(ranks))] = ["-x", "GRANWAVE_SIMD"]
    sh(cmd, log, env=env)
    with open(log) as f:
        m = re.search(r"granwave: ([0-9.eE+-]+) particle-steps per second", f.read())
    with h5py.File(out, "r") as f:
        # The numbers only: `<name>_units` attributes (docs/file-format.md) are strings.
        attrs = f["perf"].attrs
        perf = {k: float(v) for k, v in attrs.items()
                if not k.endswith("_units") and k != "simd_target"}
        perf["simd_target"] = str(attrs.get("simd_target", "?"))
    perf["printed_particle_steps_per_second"] = float(m.group(1)) if m else None
    perf["others_cores"] = LAST["others_cores"]
    return perf


# ---------------------------------------------------------------- LAMMPS


def lammps_setup(run_file, workdir, tag):
    """Data file and -var values for p_wave_bench.in from a granwave run file."""
    run = xc.read_run_file(run_file)
    cfg = run["cfg"]
    contact = cfg.get("contact", {})
    kt = float(contact.get("kt", 0.0))
    # lammps_parameters() is the cross-check's (frictionless) reading of the run
    # parameters; the tangential spring is added here from the same config.
    frictionless_view = dict(run)
    frictionless_view["cfg"] = copy.deepcopy(cfg)
    frictionless_view["cfg"].setdefault("contact", {})["kt"] = 0.0
    par = xc.lammps_parameters(frictionless_view)
    n_layers = par.pop("n_layers")
    if kt != 0.0:
        mu_s, mu_d = float(contact.get("mu_s", 0.5)), float(contact.get("mu_d", 0.5))
        if mu_s != mu_d:
            raise RuntimeError("LAMMPS gran/hooke/history has one friction coefficient: mu_s != mu_d")
        if float(contact.get("gamma_t", 0.0)) != 0.0:
            raise RuntimeError("benchmark input uses dampflag 0: contact.gamma_t must be 0")
        par.update(pair="gran/hooke/history", kt=repr(kt), xmu=repr(mu_s))
    else:
        par.update(pair="gran/hooke", kt="0.0", xmu="0.0")
    # Layer bins for compute chunk/atom bin/1d z: centred on the layers' mean z.
    z = run["position0"][:, 2]
    zl = np.array([z[run["layer"] == l].mean() for l in range(n_layers)])
    dz = float(np.mean(np.diff(zl)))
    par.update(zorigin=repr(float(zl[0] - 0.5 * dz)), dz=repr(dz))
    par["skin"] = repr(float(cfg.get("neighbor", {}).get("skin", 0.1 * cfg["packing"]["radius"])))
    data = os.path.join(workdir, f"{tag}.data")
    xc.write_data_file(data, run, n_layers)
    return data, par, len(run["id"])


def lammps_run(args, data, par, workdir, tag, ranks=None, record=True):
    log = os.path.join(workdir, f"{tag}.log.lammps")
    cmd = [args.lammps, "-nocite", "-in", LAMMPS_INPUT, "-log", log, "-screen", "none",
           "-var", "datafile", data, "-var", "chunkfile", os.path.join(workdir, f"{tag}.chunks"),
           "-var", "record", "1" if record else "0"]
    for k, v in par.items():
        cmd += ["-var", k, v]
    if ranks is not None:
        cmd = mpirun(ranks) + cmd
    sh(cmd, os.path.join(workdir, f"{tag}.out"))
    with open(log) as f:
        m = LOOP_RE.search(f.read())
    if not m:
        raise RuntimeError(f"no 'Loop time' line in {log}")
    loop, procs, steps, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))
    return {"loop_seconds": loop, "procs": procs, "steps": steps, "atoms": atoms,
            "particle_steps_per_second": atoms * steps / loop, "others_cores": LAST["others_cores"]}


# ---------------------------------------------------------------- reporting


def med(values):
    return statistics.median(values)


def fmt(x):
    return f"{x:.3g}"


def single_core(args, results):
    print(f"== one core, {args.reps} repetitions interleaved (granwave, LAMMPS, ...) ==")
    setups = {}
    for name in args.cases:
        case = CASES[name]
        out = os.path.join(args.workdir, f"gw_{name}.h5")
        granwave_run(args, os.path.join(ROOT, case["input"]), out,
                     os.path.join(args.workdir, f"gw_{name}_setup.log"))
        setups[name] = lammps_setup(out, args.workdir, f"lmp_{name}")
        data, par, atoms = setups[name]
        print(f"{name}: {atoms} particles, {par['nsteps']} steps, LAMMPS {par['pair']} "
              f"kn={par['kn']} kt={par['kt']} xmu={par['xmu']} skin={par['skin']}")
    keys = [(name, t) for name in args.cases for t in args.simd_targets]
    runs = {f"{name}@{t}": {"case": name, "simd_target": t, "granwave": [], "lammps": [],
                            "others_cores": [], "rejected": []} for name, t in keys}
    for rep in range(args.reps):
        for name, target in keys:
            case = CASES[name]
            data, par, _ = setups[name]
            out = os.path.join(args.workdir, f"gw_{name}.h5")
            tag = f"{name}_{target}_{rep}"
            g, l, rej = measured_pair(
                lambda: granwave_run(args, os.path.join(ROOT, case["input"]), out,
                                     os.path.join(args.workdir, f"gw_{tag}.log"), simd=target),
                lambda: lammps_run(args, data, par, args.workdir, f"lmp_{tag}"),
                f"{name} {target} rep {rep}")
            if target != "best" and g["simd_target"] != target:
                raise RuntimeError(f"asked for SIMD target {target}, /perf says {g['simd_target']}")
            key = f"{name}@{target}"
            runs[key]["others_cores"].append([g["others_cores"], l["others_cores"]])
            runs[key]["rejected"].extend(rej)
            if int(g["steps"]) != l["steps"] or int(g["particles"]) != l["atoms"]:
                raise RuntimeError(f"{key}: granwave {g['steps']} steps x {g['particles']} "
                                   f"vs LAMMPS {l['steps']} x {l['atoms']}")
            runs[key]["granwave"].append(g["particle_steps_per_second"])
            runs[key]["lammps"].append(l["particle_steps_per_second"])
            print(f"  rep {rep}: {key:20s} granwave {fmt(g['particle_steps_per_second'])}  "
                  f"LAMMPS {fmt(l['particle_steps_per_second'])}  (wall {g['wall_seconds']:.2f} s "
                  f"/ loop {l['loop_seconds']:.2f} s; others {g['others_cores']:.2f}/"
                  f"{l['others_cores']:.2f} cores)", flush=True)
    print()
    print("| case | SIMD target | granwave median [p-steps/s] | LAMMPS median [p-steps/s] "
          "| ratio of medians | median of paired ratios (min-max) |")
    print("|---|---|---|---|---|---|")
    for r in runs.values():
        g, l = med(r["granwave"]), med(r["lammps"])
        pairs = [a / b for a, b in zip(r["granwave"], r["lammps"])]
        r.update(granwave_median=g, lammps_median=l, ratio=g / l, paired_ratios=pairs,
                 paired_ratio_median=med(pairs))
        print(f"| {r['case']} ({CASES[r['case']]['pair']}) | {r['simd_target']} | {fmt(g)} "
              f"| {fmt(l)} | {g / l:.2f} | {med(pairs):.2f} ({min(pairs):.2f}-{max(pairs):.2f}) |")
    print()
    results["single_core"] = runs


def mpi_scaling(args, results):
    ov = ["packing.nx=8", "packing.ny=8", "packing.layers=800", f"run.duration={args.mpi_duration}"]
    inp = os.path.join(ROOT, CASES["frictionless"]["input"])
    print(f"== granwave 8x8x800 frictionless, mpirun -n 1 vs -n 2, {args.mpi_reps} repetitions, "
          f"run.duration={args.mpi_duration} ==")
    out = os.path.join(args.workdir, "gw_mpi.h5")
    runs = {"granwave_1": [], "granwave_2": [], "wall_1": [], "wall_2": [], "others_cores": [],
            "rejected": []}
    for rep in range(args.mpi_reps):
        pair = measured_pair(
            *[(lambda n=n: granwave_run(args, inp, out,
                                        os.path.join(args.workdir, f"gw_mpi{n}_{rep}.log"),
                                        overrides=ov, ranks=n)) for n in (1, 2)],
            f"granwave 8x8x800 rep {rep}")
        runs["rejected"].extend(pair[2])
        for n, g in zip((1, 2), pair[:2]):
            runs[f"granwave_{n}"].append(g["particle_steps_per_second"])
            runs[f"wall_{n}"].append(g["wall_seconds"])
            runs["others_cores"].append(g["others_cores"])
            print(f"  rep {rep}: {n} rank(s) {fmt(g['particle_steps_per_second'])} p-steps/s "
                  f"(wall {g['wall_seconds']:.1f} s, {int(g['steps'])} steps, "
                  f"{int(g['particles'])} particles; others {g['others_cores']:.2f} cores)",
                  flush=True)
    g1, g2 = med(runs["granwave_1"]), med(runs["granwave_2"])
    pairs = [b / a for a, b in zip(runs["granwave_1"], runs["granwave_2"])]
    runs.update(median_1=g1, median_2=g2, speedup=g2 / g1, paired_speedups=pairs,
                paired_speedup_median=med(pairs))
    best = max(runs["granwave_2"]) / max(runs["granwave_1"])
    runs["speedup_of_bests"] = best
    print(f"granwave: 1 rank {fmt(g1)}, 2 ranks {fmt(g2)}, speed-up of medians {g2 / g1:.2f}, "
          f"median of paired speed-ups {med(pairs):.2f} ({min(pairs):.2f}-{max(pairs):.2f}), "
          f"of the best runs {best:.2f}")
    if args.lammps_mpi:
        data, par, atoms = lammps_setup(out, args.workdir, "lmp_mpi")
        par["nsteps"] = str(round(args.lammps_mpi_duration / float(par["dt"])))
        print(f"== LAMMPS gran/hooke 8x8x800, 1 vs 2 ranks, {args.mpi_reps} repetitions, "
              f"{par['nsteps']} steps ==")
        runs["lammps_1"], runs["lammps_2"] = [], []
        for rep in range(args.mpi_reps):
            pair = measured_pair(
                *[(lambda n=n: lammps_run(args, data, par, args.workdir, f"lmp_mpi{n}_{rep}",
                                          ranks=n)) for n in (1, 2)],
                f"LAMMPS 8x8x800 rep {rep}")
            runs["rejected"].extend(pair[2])
            for n, l in zip((1, 2), pair[:2]):
                runs[f"lammps_{n}"].append(l["particle_steps_per_second"])
                runs["others_cores"].append(l["others_cores"])
                print(f"  rep {rep}: {n} rank(s) {fmt(l['particle_steps_per_second'])} p-steps/s "
                      f"(loop {l['loop_seconds']:.1f} s; others {l['others_cores']:.2f} cores)",
                      flush=True)
        l1, l2 = med(runs["lammps_1"]), med(runs["lammps_2"])
        pairs = [b / a for a, b in zip(runs["lammps_1"], runs["lammps_2"])]
        runs.update(lammps_median_1=l1, lammps_median_2=l2, lammps_speedup=l2 / l1,
                    lammps_paired_speedups=pairs, lammps_paired_speedup_median=med(pairs))
        best = max(runs["lammps_2"]) / max(runs["lammps_1"])
        runs["lammps_speedup_of_bests"] = best
        print(f"LAMMPS: 1 rank {fmt(l1)}, 2 ranks {fmt(l2)}, speed-up of medians {l2 / l1:.2f}, "
              f"median of paired speed-ups {med(pairs):.2f} ({min(pairs):.2f}-{max(pairs):.2f}), "
              f"of the best runs {best:.2f}")
    if os.path.exists(out):
        os.remove(out)
    print()
    results["mpi"] = runs


PHASE_CONFIGS = [
    # name, ranks, extra args
    ("4x4x200_1rank", 1, ["--steps", "5000"]),
    ("4x4x200_2ranks", 2, ["--steps", "5000"]),
    ("4x4x200_2ranks_sync", 2, ["--steps", "5000", "--sync"]),
    ("kt02_4x4x200_1rank", 1, ["--steps", "1500"]),
    ("kt02_4x4x200_2ranks", 2, ["--steps", "1500"]),
    ("8x8x800_1rank", 1, ["--set", "packing.nx=8", "--set", "packing.ny=8", "--set",
                          "packing.layers=800", "--steps", "1000", "--loops", "100"]),
    ("8x8x800_2ranks", 2, ["--set", "packing.nx=8", "--set", "packing.ny=8", "--set",
                           "packing.layers=800", "--steps", "1000", "--loops", "100"]),
    ("4x4x20000_2ranks", 2, ["--set", "packing.layers=20000", "--steps", "50", "--warmup", "10",
                             "--loops", "20", "--repeat", "3"]),
]


def merge_medians(objs):
    """Median of every numeric leaf over a list of equally shaped JSON objects."""
    first = objs[0]
    if isinstance(first, dict):
        return {k: merge_medians([o[k] for o in objs]) for k in first}
    if isinstance(first, (int, float)) and not isinstance(first, bool):
        return med(objs)
    return first


def phases(args, results):
    print(f"== bench_mpi_phases, {args.phase_reps} rounds, configurations interleaved, medians ==")
    raw = {name: [] for name, _, _ in PHASE_CONFIGS}
    coll = []
    for rep in range(args.phase_reps):
        for name, n, extra in PHASE_CONFIGS:
            inp = CASES["frictional" if name.startswith("kt02") else "frictionless"]["input"]
            log = os.path.join(args.workdir, f"phases_{name}_{rep}.log")
            for attempt in range(1 + QUIET["retries"]):
                wait_quiet()
                sh(mpirun(n) + [args.phases, os.path.join(ROOT, inp)] + extra, log)
                if QUIET["max_others"] is None or LAST["others_cores"] <= QUIET["max_others"]:
                    break
                print(f"    ({name}: other work kept {LAST['others_cores']:.2f} cores busy; "
                      f"{'repeating' if attempt < QUIET['retries'] else 'keeping it'})", flush=True)
            with open(log) as f:
                raw[name].append(json.loads([ln for ln in f if ln.startswith("{")][-1]))
            raw[name][-1]["others_cores"] = LAST["others_cores"]
        wait_quiet()
        log = os.path.join(args.workdir, f"collectives_{rep}.log")
        sh(mpirun(2) + [args.phases, "--collectives", "200,800,2000,20000"], log)
        with open(log) as f:
            coll.append(json.loads([ln for ln in f if ln.startswith("{")][-1]))
        print(f"  round {rep} done", flush=True)
    out = {}
    for name, _, _ in PHASE_CONFIGS:
        m = merge_medians(raw[name])
        m["repetitions"] = raw[name]
        out[name] = m
        iso = m["isolated_per_call_s"]
        print(f"{name}: {m['seconds_per_step'] * 1e6:.1f} us/step, compute "
              f"{m['compute_per_step_max_s'] * 1e6:.1f} us/step (max rank), halo "
              f"{m['phases_per_step_max_s']['update_halo'] * 1e6:.2f} us/step in loop, isolated "
              f"halo {iso['update_halo'] * 1e6:.2f} us, max_all {iso['max_all'] * 1e6:.2f} us, "
              f"sample {iso['sample'] * 1e6:.1f} us (layer_sums {iso['sample_layer_sums'] * 1e6:.1f} "
              f"us), migrate {iso['migrate_rebuild'] * 1e6:.1f} us, neighbour build "
              f"{iso['neighbor_build'] * 1e6:.1f} us; compute max/min rank "
              f"{m['compute_per_step_max_s'] / m['compute_per_step_min_s']:.2f}", flush=True)
    # Paired (same round) ratios of the step loop, 1 rank against 2.
    for a, b in (("4x4x200_1rank", "4x4x200_2ranks"), ("kt02_4x4x200_1rank", "kt02_4x4x200_2ranks"),
                 ("8x8x800_1rank", "8x8x800_2ranks")):
        pairs = [x["seconds_per_step"] / y["seconds_per_step"] for x, y in zip(raw[a], raw[b])]
        out[f"speedup_{b}"] = {"paired": pairs, "median": med(pairs)}
        print(f"step-loop speed-up {a} -> {b}: median {med(pairs):.2f} "
              f"({min(pairs):.2f}-{max(pairs):.2f})")
    c = merge_medians(coll)
    c["repetitions"] = coll
    out["collectives_2ranks"] = c
    print("raw MPI on 2 ranks (medians, per call): allreduce(1 double) "
          f"{c['allreduce_1_double_s'] * 1e6:.2f} us, halo exchange {c['halo_exchange_16x9_doubles_s'] * 1e6:.2f} us, "
          f"alltoall(1 int) {c['alltoall_1_int_s'] * 1e6:.2f} us, allgatherv of L x 18 doubles: "
          + ", ".join(f"L={L} {t * 1e6:.1f} us" for L, t in c["allgatherv_layer_sums_s"].items()))
    print()
    results["phases"] = out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--granwave", required=True)
    ap.add_argument("--lammps", default="/usr/bin/lmp")
    ap.add_argument("--workdir", required=True)
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--cases", default="frictionless,frictional")
    ap.add_argument("--simd-targets", default="best",
                    help="comma-separated GRANWAVE_SIMD values for the one-core pairs, or all")
    ap.add_argument("--no-single", action="store_true", help="skip the one-core comparison")
    ap.add_argument("--mpi", action="store_true", help="granwave 1 vs 2 ranks on 8x8x800")
    ap.add_argument("--mpi-reps", type=int, default=3)
    ap.add_argument("--mpi-duration", type=float, default=1.0e-3)
    ap.add_argument("--lammps-mpi", action="store_true", help="also LAMMPS 1 vs 2 ranks")
    ap.add_argument("--lammps-mpi-duration", type=float, default=4.0e-4)
    ap.add_argument("--phases", help="bench_mpi_phases binary: per-phase timings")
    ap.add_argument("--phase-reps", type=int, default=3)
    ap.add_argument("--quiet-below", type=float, default=None,
                    help="before each run wait until other work keeps fewer cores busy")
    ap.add_argument("--quiet-timeout", type=float, default=120.0)
    ap.add_argument("--max-others", type=float, default=None,
                    help="repeat a measurement if other work kept more cores busy meanwhile")
    ap.add_argument("--retries", type=int, default=3)
    args = ap.parse_args()
    QUIET.update(threshold=args.quiet_below, timeout=args.quiet_timeout,
                 max_others=args.max_others, retries=args.retries)
    args.cases = [c for c in args.cases.split(",") if c]
    args.granwave = os.path.abspath(args.granwave)
    supported = simd_targets(args)
    args.simd_targets = (supported if args.simd_targets == "all"
                         else [t for t in args.simd_targets.split(",") if t])
    for t in args.simd_targets:
        if t != "best" and t not in supported:
            ap.error(f"SIMD target {t} not among this CPU's {', '.join(supported)}")
    print(f"force-pass SIMD targets this CPU runs: {' '.join(supported)}")
    for c in args.cases:
        if c not in CASES:
            ap.error(f"unknown case {c}; known: {', '.join(CASES)}")
    args.granwave = os.path.abspath(args.granwave)
    if args.phases:
        args.phases = os.path.abspath(args.phases)
    args.workdir = os.path.abspath(args.workdir)
    os.makedirs(args.workdir, exist_ok=True)
    os.environ.setdefault("OMP_NUM_THREADS", "1")

    results = {"granwave": args.granwave, "lammps": args.lammps,
               "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"), "load_start": loadavg()}
    path = os.path.join(args.workdir, "results.json")
    try:
        if not args.no_single:
            single_core(args, results)
        if args.mpi:
            mpi_scaling(args, results)
        if args.phases:
            phases(args, results)
    finally:
        results["load_end"] = loadavg()
        with open(path, "w") as f:
            json.dump(results, f, indent=1)
        print(f"results: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
