#!/usr/bin/python3
"""P-wave speed against polydispersity (thesis Fig. 4.9 left; docs/validation.md, "Weak
polydispersity"): the DEM speed of each relaxed packing against the affine
stiffness-tensor speed V_pz of the same packing, both from `granwave analyze --json` of
its run file. Prints a Markdown table (mean ± std over seeds per Da) and, with
--figure FILE, plots both against Da.

usage: /usr/bin/python3 scripts/poly_speed_vs_da.py daX_sN.json ... [--figure FILE.png]
X is Da in units of delta (the equilibrium overlap, 1e-6 m), N the seed. The DEM speed is
analyze's v_m: the linear fit of the first maximum's arrival time over the fit layers
(10..150 of 200), the thesis's V_p1 of chapter 4.
"""
import argparse
import json
import os
import re
from collections import defaultdict

import numpy as np

COLUMNS = (("v_m", ("tof", "speed_peak")), ("v_5", ("tof", "speed_5")),
           ("v_0", ("tof", "speed_zero")), ("SRT v_p(low)", ("srt", "vp_low")),
           ("tensor V_pz", ("stiffness", "vp_z")))


def load(paths):
    by_da = defaultdict(list)
    for p in paths:
        m = re.match(r"da([0-9.]+)_s([0-9]+)\.json$", os.path.basename(p))
        if not m:
            raise SystemExit(f"poly_speed_vs_da: {p}: name is not daX_sN.json")
        with open(p) as f:
            o = json.load(f)
        by_da[float(m.group(1))].append({name: o[a][b] for name, (a, b) in COLUMNS})
    return dict(sorted(by_da.items()))


def stats(rows, name):
    x = np.asarray([r[name] for r in rows], dtype=float)
    return x.mean(), (x.std(ddof=1) if len(x) > 1 else 0.0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("files", nargs="+")
    parser.add_argument("--figure")
    args = parser.parse_args()
    by_da = load(args.files)
    header = " | ".join(name for name, _ in COLUMNS)
    print(f"| Da / delta | packings | {header} | (V_pz - v_m) / v_m |")
    print("|---" * (len(COLUMNS) + 3) + "|")
    curves = defaultdict(list)
    for da, rows in by_da.items():
        cells = []
        for name, _ in COLUMNS:
            m, s = stats(rows, name)
            curves[name].append((da, m, s))
            cells.append(f"{m:.1f} ± {s:.1f}")
        dev = np.mean([(r["tensor V_pz"] - r["v_m"]) / r["v_m"] for r in rows])
        print(f"| {da:g} | {len(rows)} | {' | '.join(cells)} | {100 * dev:+.1f} % |")
    if args.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 3.5))
        for name, style in (("v_m", "o-"), ("tensor V_pz", "s--")):
            da, m, s = map(np.asarray, zip(*curves[name]))
            label = "DEM v_m (first-maximum fit)" if name == "v_m" else "affine tensor V_pz"
            ax.errorbar(da, m, yerr=s, fmt=style, capsize=3, label=label)
        ax.set_xlabel("Da / delta")
        ax.set_ylabel("P-wave speed [m/s]")
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.figure, dpi=110)


if __name__ == "__main__":
    main()
