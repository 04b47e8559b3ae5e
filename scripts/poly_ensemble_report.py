#!/usr/bin/python3
"""Summarises a `granwave ensemble` file of P waves (docs/validation.md, "Weak polydispersity").

Prints the per-realization summaries (coordination number, first-lobe speed, clapping)
with mean and spread, the transmitted band from the averaged frequency-space diagram
|F(f, z)|, and the low-frequency speed from the averaged dispersion image |F(f, k)|; with
--figures DIR, writes both images as PNG (thesis Figs. 5.3 and 5.4).

usage: /usr/bin/python3 scripts/poly_ensemble_report.py FILE.h5 [--near L1] [--far L2]
                                                         [--figures DIR]
Without --near/--far the two layers come from the bar's length L as `granwave analyze`
derives its layer ranges (docs/input-reference.md): near = round(L/20), far = round(3L/10),
so 10 and 60 on the 200-layer bar.
"""
import argparse
import sys

import h5py
import numpy as np


MINIMUM_LAYERS = 8  # as granwave analyze (kMinimumAnalysisLayers)


def derived_layers(layers):
    """The default near and far layers of a bar of `layers` layers (at least 3 apart,
    never the source layer 1)."""
    near = max(round(layers / 20), 2)
    return near, max(round(3 * layers / 10), near + 2)


def refuse(message):
    """Bad input: the message on stderr, exit status 2 (as granwave's own tools)."""
    print(message, file=sys.stderr)
    sys.exit(2)


def kind(f):
    k = f.attrs.get("kind", "")
    return k.decode() if isinstance(k, bytes) else str(k)


def band_edge(freq, near, far, ratio):
    """Lowest frequency above which the far/near amplitude ratio stays below `ratio`."""
    transmitted = far >= ratio * near
    above = np.nonzero(transmitted & (freq > 0))[0]
    if len(above) == 0:
        return 0.0
    # the first frequency after the last contiguous transmitted run starting at low f
    edge = above[0]
    while edge + 1 < len(freq) and transmitted[edge + 1]:
        edge += 1
    return freq[edge]


def ridge_speed(freq, k, image, f_max):
    """Amplitude-weighted fit w = c k of the ridge f_peak(k) for k > 0 up to f_max."""
    ks, ws, weights = [], [], []
    for q in np.nonzero(k > 0)[0]:
        column = image[:, q]
        j = int(np.argmax(column[1:])) + 1
        if freq[j] > f_max:
            break
        ks.append(k[q])
        ws.append(2 * np.pi * freq[j])
        weights.append(column[j])
    ks, ws, weights = map(np.asarray, (ks, ws, weights))
    if len(ks) < 2:
        return float("nan"), 0
    # weighted least squares through the origin
    return float(np.sum(weights * ks * ws) / np.sum(weights * ks * ks)), len(ks)


def cutoff_weighted_ridge(freq, k, image, factor, f_lo, f_hi):
    """Thesis 5.1.3: per frequency, the mean k > 0 weighted by the coefficients above
    `factor` x the average coefficient; slope of w(k) over [f_lo, f_hi] (through the origin).
    Returns the slope, the number of frequencies used and those with nothing above the
    cut-off (band gaps)."""
    positive = k > 0
    cut = factor * image[:, positive].mean()
    ks, ws, gaps = [], [], []
    for j, f in enumerate(freq):
        row = image[j, positive]
        weights = np.where(row > cut, row, 0.0)
        if weights.sum() == 0:
            gaps.append(f)
            continue
        if f_lo <= f <= f_hi:
            ks.append(np.sum(weights * k[positive]) / weights.sum())
            ws.append(2 * np.pi * f)
    ks, ws = np.asarray(ks), np.asarray(ws)
    slope = float(np.sum(ks * ws) / np.sum(ks * ks)) if len(ks) >= 2 else float("nan")
    return slope, len(ks), np.asarray(gaps)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("file")
    parser.add_argument("--near", type=int, default=None,
                        help="near layer (default round(L/20) of the bar's L layers: 10 of 200)")
    parser.add_argument("--far", type=int, default=None,
                        help="far layer (default round(3L/10): 60 of 200)")
    parser.add_argument("--ratio", type=float, default=0.1,
                        help="far/near amplitude ratio that counts as transmitted (0.1)")
    parser.add_argument("--figures", help="directory for PNG figures")
    args = parser.parse_args()

    with h5py.File(args.file, "r") as f:
        if kind(f) != "granwave_ensemble":
            refuse(f"poly_ensemble_report: {args.file} is not an ensemble file (kind "
                     f"{kind(f) or 'none'}); it reads the files of `granwave ensemble --out` "
                     f"(granwave_ensemble)")
        e = f["ensemble"]
        r = e["realizations"]
        c, speed, clap = r["coordination_number"][:], r["speed"][:], r["clapping"][:]
        freq, k = e["frequency"][:], e["wavenumber"][:]
        spec, spec_err = e["spectrum_mean"][:], e["spectrum_stderr"][:]
        disp = e["dispersion_mean"][:]
        z = e["layer_z"][:]
        n = len(c)
        print(f"{args.file}: {n} realizations, field {f.attrs['field']}")

    def stats(name, x, unit=""):
        sd = np.std(x, ddof=1) if len(x) > 1 else 0.0
        print(f"  {name}: mean {np.mean(x):.4g}{unit}, std {sd:.3g}, "
              f"standard error {sd / np.sqrt(len(x)):.2g}, range {np.min(x):.4g} .. {np.max(x):.4g}")

    layers = spec.shape[1]
    if layers < MINIMUM_LAYERS:
        refuse(f"poly_ensemble_report: {args.file}: the bar has {layers} layers, too short "
               f"for --near/--far (at least {MINIMUM_LAYERS} needed)")
    near_default, far_default = derived_layers(layers)
    args.near = near_default if args.near is None else args.near
    args.far = far_default if args.far is None else args.far
    for name, layer in (("--near", args.near), ("--far", args.far)):
        if not 0 <= layer < layers:
            refuse(f"poly_ensemble_report: {name} {layer} is outside the bar's {layers} layers "
                   f"(0 .. {layers - 1})")
    if args.near >= args.far:
        refuse(f"poly_ensemble_report: --near {args.near} must come before --far {args.far}")

    stats("coordination number", c)
    stats("first-lobe speed", speed, " m/s")
    stats("clapping contacts by the end", clap)
    near, far = spec[:, args.near], spec[:, args.far]
    edge = band_edge(freq, near, far, args.ratio)
    print(f"  transmitted band (|F| at layer {args.far} >= {args.ratio} x layer {args.near}): "
          f"up to {edge / 1e3:.2f} kHz")
    for target in (2e3, 5e3, 8e3, 12e3, 20e3, 30e3):
        j = int(np.argmin(np.abs(freq - target)))
        print(f"    f = {freq[j] / 1e3:5.1f} kHz: far/near = {far[j] / near[j]:.3f} "
              f"(+- {spec_err[j, args.far] / near[j]:.3f})")
    v, used, gaps = cutoff_weighted_ridge(freq, k, disp, 6.0, 2e3, 8e3)
    print(f"  low-frequency speed, cut-off (6 x mean) weighted ridge over 2-8 kHz: {v:.4g} m/s "
          f"({used} frequencies)")
    below = gaps[gaps <= 40e3]
    print(f"  frequencies below 40 kHz with no coefficient above the cut-off: "
          f"{', '.join(f'{g / 1e3:.1f}' for g in below) or 'none'} kHz")
    c_ridge, points = ridge_speed(freq, k, disp, edge)
    print(f"  low-frequency speed from the dispersion ridge below {edge / 1e3:.2f} kHz: "
          f"{c_ridge:.4g} m/s ({points} wavenumbers, amplitude-weighted)")

    if args.figures:
        import os

        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        os.makedirs(args.figures, exist_ok=True)
        fmax = 60e3
        jm = freq <= fmax
        def log_image(a):
            # grey scale over the data's own range: the fixed layers' zeros would swamp it
            logs = np.log10(np.where(a > 0, a, np.nan))
            lo, hi = np.nanpercentile(logs, [5, 99.9])
            return np.nan_to_num(logs, nan=lo), lo, hi

        fig, ax = plt.subplots(figsize=(6, 4))
        image, lo, hi = log_image(spec[jm])
        ax.pcolormesh(np.arange(len(z)), freq[jm] / 1e3, image, vmin=lo, vmax=hi,
                      shading="auto", cmap="gray_r")
        ax.set_xlabel("layer")
        ax.set_ylabel("f [kHz]")
        ax.set_title(f"<|F(f, z)|>, {n} realizations")
        fig.savefig(os.path.join(args.figures, "frequency_space.png"), dpi=120)
        fig, ax = plt.subplots(figsize=(6, 4))
        image, lo, hi = log_image(disp[jm])
        ax.pcolormesh(k, freq[jm] / 1e3, image, vmin=lo, vmax=hi, shading="auto",
                      cmap="gray_r")
        ax.set_xlabel("k [rad/m]")
        ax.set_ylabel("f [kHz]")
        ax.set_title(f"<|F(f, k)|>, {n} realizations")
        fig.savefig(os.path.join(args.figures, "dispersion.png"), dpi=120)
        print(f"  figures in {args.figures}/")


if __name__ == "__main__":
    main()
