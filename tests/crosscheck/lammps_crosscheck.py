#!/usr/bin/python3
"""Cross-check granwave's layer signals against LAMMPS on the identical packing.

validation.md, "Cross-check against an independent code": LAMMPS (granular pair styles,
fix nve/sphere) run on the identical packing with the identical pulse must give the same
layer signals. Cases (crosscheck_cases.py, docs/crosscheck-lammps.md): linear and Hertz
P waves, sticking and sliding frictional S and R waves, dashpots, background damping,
a relaxed polydisperse packing.

Steps: run granwave on the case's input (+ --set overrides), turn the run file's /packing
into a LAMMPS data file (atom type = layer + 1, exact positions at excitation, diameters,
density), run lammps_granular.in with parameters derived from the run's input, read the
fix ave/chunk output, and compare the case's /signals fields at layers 10 and 100 with
the LAMMPS layer means sample by sample (relative L2 difference).

Exit status: 0 if every difference is below the tolerance, 1 if not, 2 on setup errors.
Run with Debian's /usr/bin/python3 (needs h5py and numpy).
"""

import argparse
import os
import sys

import numpy as np

from crosscheck_cases import CASES
from crosscheck_lib import (SetupError, lammps_variables, read_ave_chunk, read_run_file,
                            relative_l2, run, run_lammps, write_data_file)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TEMPLATE = os.path.join(HERE, "lammps_granular.in")
COMPARED_LAYERS = (10, 100)


def lammps_parameters(run):
    """The old frictionless P-wave reading of a run, kept for scripts/bench_vs_lammps.py
    (benchmarks/lammps/p_wave_bench.in), which also imports read_run_file and
    write_data_file from here."""
    var, n_layers, _ = lammps_variables(run)
    words = var["pair"].split()
    if words[0] != "gran/hooke" or any(float(w) != 0.0 for w in words[2:6]):
        raise SetupError("frictionless, undamped linear contacts only: " + var["pair"])
    vel = [float(v) for v in var["source_v"].split()]
    if vel[0] != 0.0 or vel[1] != 0.0 or var["source_w"].split() != ["0.0"] * 3:
        raise SetupError("a pulse along z only")
    return {"kn": words[1], "dt": var["dt"], "nsteps": var["nsteps"], "nevery": var["nevery"],
            "source_type": var["source_type"], "source_vz": repr(vel[2]),
            "fixed_types": var["fixed_types"], "n_layers": n_layers}


def parse_args():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--case", choices=sorted(CASES), help="a case of crosscheck_cases.py")
    ap.add_argument("--input", help="granwave input instead of the case's (default case p_wave)")
    ap.add_argument("--granwave", required=True, help="path to the granwave binary")
    ap.add_argument("--lammps", required=True, help="LAMMPS executable (e.g. /usr/bin/lmp)")
    ap.add_argument("--workdir", required=True, help="directory for run files and logs")
    ap.add_argument("--packing", help="relaxed packing file (granwave relax --out) for "
                    "the cases that need one")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="extra granwave --set, after the case's (e.g. run.dt=1e-7)")
    ap.add_argument("--lever-arm", choices=["radius", "contact_point", "omit"],
                    help="contact.lever_arm to run granwave with (default: the case's; "
                    "'omit' for an engine that does not know the key)")
    ap.add_argument("--fields", help="comma-separated /signals fields (default: the case's)")
    ap.add_argument("--tolerance", type=float, help="default: the case's")
    ap.add_argument("--study", action="store_true", help="round-off study: also run LAMMPS "
                    "on the packing shifted by +0.5 m in z and compare LAMMPS with itself")
    return ap.parse_args()


def case_settings(args):
    case = dict(CASES[args.case or "p_wave"])
    if args.input:
        case["input"] = args.input
    sets = list(case["sets"])
    lever = args.lever_arm or case.get("lever_arm")
    if lever and lever != "omit":
        sets.append(f'contact.lever_arm="{lever}"')
    if case.get("packing"):
        if not args.packing:
            raise SetupError(f"case {args.case} needs --packing (granwave relax ... --out)")
        sets += ['packing.type="file"', f'packing.path="{os.path.abspath(args.packing)}"',
                 "relax.enabled=false"]
    case["sets"] = sets + args.set
    if args.fields:
        case["fields"] = args.fields.split(",")
    if args.tolerance is not None:
        case["tolerance"] = args.tolerance
    return case


def check_alignment(g, steps, dt, n):
    t_g, t_l = g["time"], steps * dt
    mis = np.abs(t_g[:n] - t_l[:n]).max()
    print(f"sample alignment: {n} samples, t[{n - 1}] = {t_g[n - 1]:.9g} s, "
          f"lammps step {steps[n - 1]}, max |dt| {mis:.3g} s")
    if steps[0] != 0 or mis > 1e-9 * max(abs(t_g[n - 1]), dt):
        print("FAIL: samples are not aligned (LAMMPS sample 0 must be step 0, t = n * interval)")
        return False
    return True


def check_fixed(g, lmp, fixed_layers, n):
    ok = True
    for field in lmp:
        for l in fixed_layers:
            mg, ml = np.abs(g["signals"][field][:n, l]).max(), np.abs(lmp[field][:n, l]).max()
            if mg != 0.0 or ml != 0.0:
                print(f"FAIL: fixed layer {l} moves: max |{field}| granwave {mg:.3g}, "
                      f"lammps {ml:.3g}")
                ok = False
    return ok


def field_layers(spec):
    """'v_z' -> ('v_z', (10, 100)); 'w_z:1' -> ('w_z', (1,)) for a signal that stays put."""
    name, _, layers = spec.partition(":")
    return name, tuple(int(l) for l in layers.split("+")) if layers else COMPARED_LAYERS


def compare(label, a, b, fields, tolerance, n):
    """Relative L2 of a against reference b at the compared layers; returns pass/fail."""
    ok = True
    for spec in fields:
        field, layers = field_layers(spec)
        for l in layers:
            rel = relative_l2(a[field][:n, l], b[field][:n, l])
            verdict = "" if tolerance is None else (
                " (tolerance %.1e, %s)" % (tolerance, "ok" if rel < tolerance else "FAIL"))
            print(f"{label} {field} layer {l}: relative L2 difference {rel:.3e}{verdict}")
            ok = ok and (tolerance is None or rel < tolerance)
    return ok


def wave_energy_loss(g, n):
    """1 - E_wave(end)/E_wave(0), E_wave = E_kin + E_pot - E_pot(0): what friction took."""
    e = g["ekin"][:n] + g["epot"][:n] - g["epot"][0]
    return 1.0 - e[-1] / e[0]


def main():
    args = parse_args()
    workdir = os.path.abspath(args.workdir)
    os.makedirs(workdir, exist_ok=True)
    run_file = os.path.join(workdir, "granwave.h5")
    data_file = os.path.join(workdir, "packing.data")
    if os.path.exists(run_file):
        os.remove(run_file)
    try:
        case = case_settings(args)
        print(f"case {args.case or 'p_wave'}: {case['what']}")
        cmd = [os.path.abspath(args.granwave), "run", os.path.join(ROOT, case["input"]),
               "--out", run_file]
        for s in case["sets"]:
            cmd += ["--set", s]
        print("granwave: " + " ".join(cmd[2:]))
        t_g = run(cmd, os.path.join(workdir, "granwave.log"), workdir)
        g = read_run_file(run_file)
        var, n_layers, fixed_layers = lammps_variables(g)
        write_data_file(data_file, g, n_layers)
        t_l, chunk_file = run_lammps(args.lammps, TEMPLATE, workdir, data_file, var, "main")
        print(f"wall time: granwave {t_g:.1f} s, lammps {t_l:.1f} s")
        print("lammps variables: " + ", ".join(f"{k}={v}" for k, v in var.items()))
        steps, lmp = read_ave_chunk(chunk_file, n_layers)
        if args.study:
            shifted = os.path.join(workdir, "packing_shifted.data")
            write_data_file(shifted, g, n_layers, shift_z=0.5)
            chunk_s = run_lammps(args.lammps, TEMPLATE, workdir, shifted, var, "shifted")[1]
            lmp_s = read_ave_chunk(chunk_s, n_layers)[1]
    except SetupError as e:
        print(f"crosscheck setup error: {e}", file=sys.stderr)
        return 2

    dt = float(var["dt"])
    n = min(len(g["time"]), len(steps))
    if len(g["time"]) != len(steps):
        print(f"WARNING: sample counts differ: granwave {len(g['time'])}, lammps {len(steps)}")
    fields = case["fields"]
    ok = check_alignment(g, steps, dt, n)
    ok = check_fixed(g, lmp, fixed_layers, n) and ok
    ok = compare("granwave vs lammps", g["signals"], lmp, fields, case["tolerance"], n) and ok

    loss = wave_energy_loss(g, n)
    print(f"granwave wave energy lost by the end: {loss:.3e} (sliding friction, dashpots, "
          "background damping)")
    if "min_dissipation" in case and not loss > case["min_dissipation"]:
        print(f"FAIL: contacts should slide: energy loss {loss:.3e} <= "
              f"{case['min_dissipation']:.1e}")
        ok = False

    # Information only: the worst mobile layer of the first field.
    first = field_layers(fields[0])[0]
    mobile = [l for l in range(n_layers) if l not in fixed_layers]
    rels = [relative_l2(g["signals"][first][:n, l], lmp[first][:n, l]) for l in mobile]
    worst = int(np.argmax(rels))
    print(f"all mobile layers, {first}: max relative L2 difference {rels[worst]:.3e} "
          f"(layer {mobile[worst]})")
    if args.study:
        compare("round-off study: lammps shifted vs lammps", lmp_s, lmp, fields, None, n)
        compare("round-off study: granwave vs lammps shifted", g["signals"], lmp_s, fields,
                None, n)
        srels = [relative_l2(lmp_s[first][:n, l], lmp[first][:n, l]) for l in mobile]
        print(f"round-off study, all mobile layers, {first}: max {max(srels):.3e}")

    print("crosscheck PASSED" if ok else "crosscheck FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
