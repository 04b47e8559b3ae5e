#!/usr/bin/python3
"""Mode-number spectra q(kappa, t) of the linear master equation (thesis Figs. 5.18, 5.19).

plot_master_equation.py ME.h5 [ME.h5 ...] --out OUT.png [--t-max T] [--title TEXT]
                        [--overlay SIM.h5 --dataset PATH [--time-dataset PATH]]

Each ME.h5 is a `granwave master-equation --out` file; it becomes one panel: mode number
kappa (vertical) against time t (horizontal, in ms; the equation is solved in tau = t^2
but drawn against t, as in the thesis), grey level log10 q, dark = high.

--overlay compares one ME file with a simulation: SIM.h5's dataset PATH must be
[samples x bands] like /master_equation/q (e.g. scaled amplitudes A~(kappa, t) of a
standing-wave run). Its times come from --time-dataset PATH (seconds, [samples]) or, if
that is not given, are taken to be the ME file's. The figure then has three panels: the
master equation, the simulation on the same grey scale, and the share of the inserted
modes against t for both.
"""
import argparse
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

# Grey scale over four decades: q runs from 1 (all in one band) to 1/B and below.
NORM = dict(vmin=1e-4, vmax=1.0)


def read_master_equation(path):
    with h5py.File(path, "r") as f:
        if f.attrs.get("kind") != "granwave_master_equation" or f.attrs.get("complete") != 1:
            sys.exit(f"{path}: not a complete granwave master-equation file")
        g = f["master_equation"]
        return dict(time=g["time"][:], q=g["q"][:], modes=[int(m) for m in g.attrs["modes"]],
                    bands=int(g.attrs["bands"]), c_hat=float(g.attrs["c_hat"]))


def image(ax, time, values, t_max, title):
    keep = time <= t_max
    bands = values.shape[1]
    shown = np.clip(values[keep], NORM["vmin"], None)  # log scale: zeros drawn as white
    mesh = ax.pcolormesh(time[keep] * 1e3, np.arange(1, bands + 1), shown.T, cmap="Greys",
                         norm=LogNorm(**NORM), shading="nearest")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("mode number $\\kappa$")
    ax.set_title(title, fontsize=10)
    return mesh


def label(me):
    modes = " & ".join(str(m) for m in me["modes"])
    return f"$\\kappa_i$ = {modes}"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("files", nargs="+", help="granwave master-equation files")
    p.add_argument("--out", required=True, help="PNG to write")
    p.add_argument("--t-max", type=float, default=None, help="last time drawn [s]")
    p.add_argument("--title", default=None)
    p.add_argument("--overlay", help="HDF5 file with simulated amplitudes")
    p.add_argument("--dataset", help="[samples x bands] dataset in the overlay file")
    p.add_argument("--time-dataset", help="[samples] times of the overlay dataset [s]")
    a = p.parse_args()
    if bool(a.overlay) != bool(a.dataset):
        p.error("--overlay and --dataset go together")
    if a.overlay and len(a.files) != 1:
        p.error("--overlay compares exactly one master-equation file")

    runs = [read_master_equation(path) for path in a.files]
    t_max = a.t_max if a.t_max is not None else max(r["time"][-1] for r in runs)

    if not a.overlay:
        fig, axes = plt.subplots(1, len(runs), figsize=(3.2 * len(runs) + 1.2, 3.6),
                                 squeeze=False, sharey=True)
        for k, (ax, me) in enumerate(zip(axes[0], runs)):
            mesh = image(ax, me["time"], me["q"], t_max, label(me))
            if k > 0:
                ax.set_ylabel("")
        fig.colorbar(mesh, ax=list(axes[0]), label="q", shrink=0.9)
        me = runs[0]
        fig.suptitle(a.title or f"linear master equation, B = {me['bands']}, "
                     f"$\\hat c$ = {me['c_hat']:.3g} s$^{{-2}}$", fontsize=11, y=1.04)
        fig.savefig(a.out, dpi=110, bbox_inches="tight")
        return

    me = runs[0]
    with h5py.File(a.overlay, "r") as f:
        sim = f[a.dataset][:]
        sim_time = f[a.time_dataset][:] if a.time_dataset else me["time"]
    if sim.ndim != 2 or sim.shape[1] != me["bands"] or sim.shape[0] != len(sim_time):
        sys.exit(f"{a.overlay}:{a.dataset} has shape {sim.shape}, expected "
                 f"[{len(sim_time)} x {me['bands']}] (samples x bands)")
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    image(axes[0], me["time"], me["q"], t_max, "master equation, " + label(me))
    mesh = image(axes[1], sim_time, sim, t_max, f"{a.dataset}")
    axes[1].set_ylabel("")
    fig.colorbar(mesh, ax=list(axes[:2]), label="q, A~", shrink=0.9)
    columns = [m - 1 for m in me["modes"]]
    keep, sim_keep = me["time"] <= t_max, sim_time <= t_max
    axes[2].plot(me["time"][keep] * 1e3, me["q"][keep][:, columns].sum(axis=1), "k-",
                 label="master equation")
    axes[2].plot(sim_time[sim_keep] * 1e3, sim[sim_keep][:, columns].sum(axis=1), "C3--",
                 label="simulation")
    axes[2].set_xlabel("t [ms]")
    axes[2].set_ylabel("share of the inserted modes")
    axes[2].set_ylim(0, 1.05)
    axes[2].legend(fontsize=8)
    fig.suptitle(a.title or f"master equation and {a.overlay}", fontsize=11, y=1.04)
    fig.savefig(a.out, dpi=110, bbox_inches="tight")


if __name__ == "__main__":
    main()
