#!/usr/bin/python3
"""The tablet protocol's results next to the thesis (4.2): a markdown report and figures
from the output directory of jobscripts/tablet_protocol.sh.

  scripts/tablet_report.py OUT [--figures DIR] > report.md

Reduced units of thesis Table 4.1 throughout (stress unit 1e5 Pa, time unit 1e-4 s,
length unit 1 mm). Tables: the preparation states (nu, C), the sound tests per sample
(v_5, v_10, v_m, v_0, damping ratio, main frequencies) and the compression series of
sample A (strain, axial stress, C, nu, speeds). Figures: stress-strain curve, the sound
signals and their power spectra.
"""
import argparse
import glob
import json
import math
import os
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tablet_state import state_of  # noqa: E402

LENGTH, MASS, TIME = 1e-3, 1e-6, 1e-4
STRESS = MASS / (LENGTH * TIME * TIME)
VELOCITY = LENGTH / TIME
THESIS_PREP = {"A": (0.6270, 6.097), "B": (0.6280, 6.183), "C": (0.6296, 6.020),
               "D": (0.6294, 6.191), "E": (0.6273, 6.122), "F": (0.6216, 6.454)}
THESIS_SOUND = {"A": (19.6, 18.89, 15.99, 14.94, 2.49), "B": (19.63, 18.94, 16.05, 15.04, 2.37),
                "C": (19.6, 18.91, 15.95, 14.84, 2.65), "D": (19.69, 18.99, 16.07, 15.03, 2.35),
                "E": (20.23, 19.52, 16.62, 15.71, 10.59), "F": (20.24, 19.55, 16.7, 15.86, 7.67)}
THESIS_STRAIN_C = [6.097, 6.098, 6.093, 6.090, 6.086, 6.001, 5.810, 5.592, 4.679, 4.612, 4.556]
THESIS_STRAIN_NU = [0.627, 0.627, 0.627, 0.624, 0.620, 0.613, 0.594, 0.578, 0.546, 0.537, 0.526]
THESIS_STRAIN_VM = [15.99, 16.01, 16.03, 16.13, 16.05, 16.06, 16.04, 15.84, 15.66, 15.58, 15.54]


def pulse(out, name):
    path = os.path.join(out, name + ".analysis.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)["wall_pulse"]


def per(x, unit):
    """x in reduced units, or None (a signal that never crossed its level) as it is."""
    return None if x is None else x / unit


def fmt(x, digits=4):
    return "–" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.{digits}g}"


def preparation(out):
    rows = ["| state | nu | C | C with walls | walls x × y × z [mm] |", "|---|---|---|---|---|"]
    for name in ["0_loose_compression", "1_sintering"] + [
            f"{s}/{stage}" for s in "ABCDEF" for stage in ("2_release", "3_symmetrize", "4_fix_test_axis")]:
        path = os.path.join(out, name + ".packing.h5")
        if not os.path.exists(path):
            continue
        s = state_of(path)
        ex = " × ".join(f"{e / LENGTH:.4g}" for e in s["extent"])
        rows.append(f"| {name} | {s['volume_fraction']:.4f} | {s['coordination_number']:.3f} | "
                    f"{s['coordination_with_walls']:.3f} | {ex} |")
    return "\n".join(rows)


def samples(out):
    rows = ["| sample | nu (thesis) | C | C with walls (thesis) | v_5 | v_10 | v_m | v_0 | sigma_d | thesis v_5, v_10, v_m, v_0, sigma_d |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for s in "ABCDEF":
        path = os.path.join(out, s, "4_fix_test_axis.packing.h5")
        if not os.path.exists(path):
            continue
        st = state_of(path)
        p = pulse(out, f"{s}/sound_0")
        nu0, c0 = THESIS_PREP[s]
        speeds = ["–"] * 5 if p is None else [fmt(per(p[k], VELOCITY)) for k in ("v_5", "v_10", "v_m", "v_0")] + [fmt(p["damping_ratio"], 3)]
        rows.append(f"| {s} | {st['volume_fraction']:.4f} ({nu0}) | {st['coordination_number']:.3f} | "
                    f"{st['coordination_with_walls']:.3f} ({c0}) | "
                    + " | ".join(speeds) + " | " + ", ".join(str(v) for v in THESIS_SOUND[s]) + " |")
    return "\n".join(rows)


def compression(out, figures):
    base = os.path.join(out, "A", "4_fix_test_axis.packing.h5")
    if not os.path.exists(base):
        return "", None
    l0 = state_of(base)["extent"][2]
    rows = ["| m | strain [%] | axial stress | C | C with walls (thesis) | nu (thesis) | v_m (thesis) | v_0 | sigma_d |",
            "|---|---|---|---|---|---|---|---|---|"]
    curve_strain, curve_stress, points = [], [], []
    for m in range(0, 11):
        packing = base if m == 0 else os.path.join(out, "A", f"compression_{m}.packing.h5")
        if not os.path.exists(packing):
            break
        st = state_of(packing)
        strain = 1.0 - st["extent"][2] / l0
        stress = None
        if m > 0:
            with h5py.File(os.path.join(out, "A", f"compression_{m}.h5"), "r") as f:
                g = f["signals/global"]
                lower, upper = g["wall_z_lower_position"][:], g["wall_z_upper_position"][:]
                s = 0.5 * (g["wall_z_lower_stress"][:] + g["wall_z_upper_stress"][:]) / STRESS
                curve_strain += list(1.0 - (upper - lower) / l0)
                curve_stress += list(s)
                stress = float(s[-1])
        points.append((strain, stress))
        p = pulse(out, f"A/sound_{m}")
        rows.append(f"| {m} | {100 * strain:.3f} | {fmt(stress)} | {st['coordination_number']:.3f} | "
                    f"{st['coordination_with_walls']:.3f} ({THESIS_STRAIN_C[m]}) | "
                    f"{st['volume_fraction']:.4f} ({THESIS_STRAIN_NU[m]}) | "
                    f"{fmt(None if p is None else per(p['v_m'], VELOCITY))} ({THESIS_STRAIN_VM[m]}) | "
                    f"{fmt(None if p is None else per(p['v_0'], VELOCITY))} | {fmt(None if p is None else p['damping_ratio'], 3)} |")
    slope = None
    if len(curve_strain) > 10:
        e, s = np.array(curve_strain), np.array(curve_stress)
        first = e <= 0.00217 * 1.01  # the first strain step: the elastic branch
        if np.count_nonzero(first) > 5:
            slope = float(np.polyfit(e[first], s[first], 1)[0])
        if figures:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
            fig, ax = plt.subplots(figsize=(6, 4))
            ax.plot(100 * e, s, lw=0.8, label="during the steps")
            ax.plot([100 * p[0] for p in points if p[1] is not None], [p[1] for p in points if p[1] is not None],
                    "o", label="relaxed states")
            ax.set_xlabel("axial strain [%]")
            ax.set_ylabel("axial stress [reduced units, 1e5 Pa]")
            ax.set_title("Sample A, uniaxial unconfined compression")
            ax.legend()
            fig.tight_layout()
            fig.savefig(os.path.join(figures, "tablets_stress_strain.png"), dpi=120)
            plt.close(fig)
    text = "\n".join(rows)
    if slope is not None:
        peak = max(curve_stress)
        text += (f"\n\nInitial slope D = dsigma/deps over the first step: {slope:.4g} (thesis 225.6); "
                 f"peak axial stress {peak:.4g} = {peak / 10.0:.3g} p_s (thesis about p_s/4).")
    return text, slope


def sound_figure(out, figures):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for s in "ABCDEF":
        path = os.path.join(out, s, "sound_0.h5")
        if not os.path.exists(path):
            continue
        with h5py.File(path, "r") as f:
            t = f["signals/time"][:] / TIME
            g = f["signals/global"]
            src = (g["wall_z_lower_stress"][:] - g["wall_z_lower_stress"][0]) / STRESS
            rcv = (g["wall_z_upper_stress"][:] - g["wall_z_upper_stress"][0]) / STRESS
        a.plot(t, src, lw=0.8, label=s)
        b.plot(t, rcv, lw=0.8, label=s)
    for ax, title in ((a, "source wall"), (b, "receiver wall")):
        ax.set_xlabel("t [reduced, 100 us]")
        ax.set_ylabel("sigma - sigma(0) [reduced]")
        ax.set_title(title)
        ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "tablets_sound_signals.png"), dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out")
    ap.add_argument("--figures", help="directory for the PNG figures")
    args = ap.parse_args()
    if args.figures:
        os.makedirs(args.figures, exist_ok=True)
    print("### Preparation states\n")
    print(preparation(args.out))
    print("\n### Sound tests of the prepared samples (speeds in mm/100 us)\n")
    print(samples(args.out))
    table, _ = compression(args.out, args.figures)
    if table:
        print("\n### Compression of sample A\n")
        print(table)
    if args.figures:
        sound_figure(args.out, args.figures)


if __name__ == "__main__":
    sys.exit(main())
