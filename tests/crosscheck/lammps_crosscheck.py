#!/usr/bin/python3
"""Cross-check granwave's frictionless P-wave layer signals against LAMMPS.

validation.md, "Cross-check against an independent code": LAMMPS (pair_style gran/hooke,
fix nve/sphere) run on the identical packing with the identical pulse must give layer
signals within a relative L2 difference of 1e-3 of granwave's for layers 10 and 100.

Steps: run granwave on --input, turn the run file's /packing into a LAMMPS data file
(atom type = layer + 1, exact positions at excitation, diameters, density), run
lammps_p_wave.in with the run's parameters, read the fix ave/chunk output, and compare
/signals/v_z of layers 10 and 100 with the LAMMPS layer means sample by sample.

Exit status: 0 if both differences are below --tolerance, 1 if not, 2 on setup errors.
Run with Debian's /usr/bin/python3 (needs h5py and numpy).
"""

import argparse
import math
import os
import subprocess
import sys
import time
import tomllib

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
LAMMPS_INPUT = os.path.join(HERE, "lammps_p_wave.in")
COMPARED_LAYERS = (10, 100)


class SetupError(Exception):
    pass


def run(cmd, log_path, cwd):
    """Runs cmd with stdout+stderr to log_path; raises SetupError on failure."""
    t0 = time.monotonic()
    with open(log_path, "w") as log:
        proc = subprocess.run(cmd, cwd=cwd, stdout=log, stderr=subprocess.STDOUT)
    elapsed = time.monotonic() - t0
    if proc.returncode != 0:
        with open(log_path) as log:
            tail = "".join(log.readlines()[-20:])
        raise SetupError(f"{' '.join(cmd)} failed with exit status {proc.returncode} "
                         f"(log {log_path}):\n{tail}")
    return elapsed


def read_run_file(path):
    with h5py.File(path, "r") as f:
        if int(f.attrs.get("complete", 0)) != 1:
            raise SetupError(f"{path}: run file not marked complete")
        cfg = tomllib.loads(f.attrs["input"])
        p = f["packing"]
        run = {
            "cfg": cfg,
            "id": p["id"][...],
            "radius": p["radius"][...],
            "position0": p["position0"][...],
            "layer": p["layer"][...].astype(np.int64),
            "fixed": p["fixed"][...].astype(bool),
            "box_lo": np.asarray(p.attrs["box_lo"], dtype=float),
            "box_hi": np.asarray(p.attrs["box_hi"], dtype=float),
            "time": f["signals/time"][...],
            "v_z": f["signals/v_z"][...],
        }
    return run


def lammps_parameters(run):
    """The -var values for lammps_p_wave.in; refuses setups that input cannot represent."""
    cfg = run["cfg"]
    contact = cfg.get("contact", {})
    if contact.get("normal", "linear") != "linear":
        raise SetupError("cross-check needs contact.normal = 'linear' (gran/hooke)")
    for key in ("gamma_n", "kt"):
        if float(contact.get(key, 0.0)) != 0.0:
            raise SetupError(f"cross-check is frictionless and undamped: contact.{key} must be 0")
    periodic = set(cfg.get("packing", {}).get("periodic", []))
    if periodic != {"x", "y"}:
        raise SetupError(f"cross-check needs packing.periodic = ['x', 'y'], got {sorted(periodic)}")

    source = cfg.get("source", {})
    if source.get("type") != "velocity_pulse":
        raise SetupError("cross-check needs source.type = 'velocity_pulse'")
    vel = [float(v) for v in source["velocity"]]
    if vel[0] != 0.0 or vel[1] != 0.0:
        raise SetupError("cross-check handles a pulse along z only")

    dt = float(cfg["run"]["dt"])
    interval = float(cfg["output"]["interval"])
    nevery = round(interval / dt)
    if nevery < 1 or abs(nevery * dt - interval) > 1e-9 * interval:
        raise SetupError(f"output.interval {interval} is not a multiple of run.dt {dt}")
    nsteps = round(float(cfg["run"]["duration"]) / dt)

    layer, fixed = run["layer"], run["fixed"]
    n_layers = int(layer.max()) + 1
    fixed_layers = sorted(set(layer[fixed].tolist()))
    for l in fixed_layers:
        if not fixed[layer == l].all():
            raise SetupError(f"layer {l} is only partly fixed; the LAMMPS input fixes whole layers")
    source_layer = int(source["layer"])
    if source_layer < 0:
        source_layer += n_layers

    return {
        "kn": repr(float(contact["kn"])),
        "dt": repr(dt),
        "nsteps": str(nsteps),
        "nevery": str(nevery),
        "source_type": str(source_layer + 1),
        "source_vz": repr(vel[2]),
        "fixed_types": " ".join(str(l + 1) for l in fixed_layers),
        "n_layers": n_layers,
    }


def write_data_file(path, run, n_types):
    density = float(run["cfg"]["particles"]["density"])
    lo, hi = run["box_lo"], run["box_hi"]
    pos = run["position0"]
    if np.any(pos < lo) or np.any(pos >= hi):
        raise SetupError("a particle lies outside the run file's box")
    with open(path, "w") as out:
        out.write("granwave /packing -> LAMMPS atom_style sphere (type = layer + 1)\n\n")
        out.write(f"{len(pos)} atoms\n{n_types} atom types\n\n")
        for d, name in enumerate("xyz"):
            out.write(f"{lo[d]:.17g} {hi[d]:.17g} {name}lo {name}hi\n")
        out.write("\nAtoms # sphere\n\n")
        for i in range(len(pos)):
            out.write(f"{int(run['id'][i]) + 1} {int(run['layer'][i]) + 1} "
                      f"{2.0 * run['radius'][i]:.17g} {density:.17g} "
                      f"{pos[i, 0]:.17g} {pos[i, 1]:.17g} {pos[i, 2]:.17g}\n")


def read_ave_chunk(path, n_chunks):
    """fix ave/chunk file -> (steps [T], values [T, n_chunks]) with chunk c at column c-1."""
    steps, rows = [], []
    with open(path) as f:
        lines = [ln.split() for ln in f if ln.strip() and not ln.startswith("#")]
    i = 0
    while i < len(lines):
        step, n = int(lines[i][0]), int(lines[i][1])
        if n != n_chunks:
            raise SetupError(f"{path}: step {step} has {n} chunks, expected {n_chunks}")
        block = np.zeros(n_chunks)
        for ln in lines[i + 1:i + 1 + n]:
            block[int(ln[0]) - 1] = float(ln[2])  # columns: chunk count vz
        steps.append(step)
        rows.append(block)
        i += 1 + n
    return np.array(steps), np.array(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--granwave", required=True, help="path to the granwave binary")
    ap.add_argument("--input", required=True, help="granwave input TOML (frictionless P wave)")
    ap.add_argument("--lammps", required=True, help="LAMMPS executable (e.g. /usr/bin/lmp)")
    ap.add_argument("--workdir", required=True, help="directory for run files and logs")
    ap.add_argument("--tolerance", type=float, default=1e-3)
    args = ap.parse_args()

    workdir = os.path.abspath(args.workdir)
    os.makedirs(workdir, exist_ok=True)
    run_file = os.path.join(workdir, "granwave.h5")
    data_file = os.path.join(workdir, "packing.data")
    chunk_file = os.path.join(workdir, "vz_layers.txt")
    for stale in (run_file, chunk_file):
        if os.path.exists(stale):
            os.remove(stale)

    try:
        t_g = run([os.path.abspath(args.granwave), "run", os.path.abspath(args.input),
                   "--out", run_file], os.path.join(workdir, "granwave.log"), workdir)
        print(f"granwave: {t_g:.1f} s, run file {run_file}")
        g = read_run_file(run_file)
        par = lammps_parameters(g)
        n_layers = par.pop("n_layers")
        write_data_file(data_file, g, n_layers)

        cmd = [args.lammps, "-nocite", "-in", LAMMPS_INPUT,
               "-log", os.path.join(workdir, "log.lammps"), "-screen", "none",
               "-var", "datafile", data_file, "-var", "chunkfile", chunk_file]
        for k, v in par.items():
            cmd += ["-var", k, v]
        t_l = run(cmd, os.path.join(workdir, "lammps.out"), workdir)
        print(f"lammps:   {t_l:.1f} s, log {os.path.join(workdir, 'log.lammps')}")
        print("lammps variables: " + ", ".join(f"{k}={v}" for k, v in par.items()))

        steps, v_l = read_ave_chunk(chunk_file, n_layers)
    except SetupError as e:
        print(f"crosscheck setup error: {e}", file=sys.stderr)
        return 2

    # Sample alignment: LAMMPS sample k is at step steps[k], t = steps[k] * dt; granwave
    # sample n is at /signals/time[n] = n * interval.
    dt = float(par["dt"])
    t_l = steps * dt
    t_g = g["time"]
    v_g = g["v_z"]
    n = min(len(t_g), len(t_l))
    ok = True
    if len(t_g) != len(t_l):
        print(f"WARNING: sample counts differ: granwave {len(t_g)}, lammps {len(t_l)}; "
              f"comparing the first {n}")
    tscale = max(abs(t_g[n - 1]), dt)
    mis = np.abs(t_g[:n] - t_l[:n]).max()
    print(f"sample alignment: granwave t[0]={t_g[0]:.9g} t[{n - 1}]={t_g[n - 1]:.9g}; "
          f"lammps t[0]={t_l[0]:.9g} (step {steps[0]}) t[{n - 1}]={t_l[n - 1]:.9g} "
          f"(step {steps[n - 1]}); max |dt| {mis:.3g} s")
    if steps[0] != 0 or mis > 1e-9 * tscale:
        print("FAIL: samples are not aligned (LAMMPS sample 0 must be step 0, t = n * interval)")
        ok = False

    # Fixed layers must stay at rest in both codes.
    fixed_layers = [int(t) - 1 for t in par["fixed_types"].split()]
    for l in fixed_layers:
        mg, ml = np.abs(v_g[:n, l]).max(), np.abs(v_l[:n, l]).max()
        if mg != 0.0 or ml != 0.0:
            print(f"FAIL: fixed layer {l} moves: max |v_z| granwave {mg:.3g}, lammps {ml:.3g}")
            ok = False

    for l in COMPARED_LAYERS:
        ref = np.linalg.norm(v_l[:n, l])
        diff = np.linalg.norm(v_g[:n, l] - v_l[:n, l])
        rel = diff / ref if ref > 0 else math.inf
        verdict = "ok" if rel < args.tolerance else "FAIL"
        print(f"layer {l}: relative L2 difference {rel:.3e} "
              f"(tolerance {args.tolerance:.1e}, {verdict})")
        if not rel < args.tolerance:
            ok = False

    # Information only: the worst mobile layer.
    mobile = [l for l in range(n_layers) if l not in fixed_layers]
    norms = np.linalg.norm(v_l[:n, mobile], axis=0)
    rels = np.linalg.norm(v_g[:n, mobile] - v_l[:n, mobile], axis=0) / np.where(norms > 0, norms, 1)
    worst = int(np.argmax(rels))
    print(f"all mobile layers: max relative L2 difference {rels[worst]:.3e} (layer {mobile[worst]})")

    print("crosscheck PASSED" if ok else "crosscheck FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
