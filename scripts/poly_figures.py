"""Figures of poly_ensemble_report.py: the frequency-space diagram (thesis Fig. 5.3), the
dispersion image with the cut-off-weighted mean wave numbers as dots (Fig. 5.4), and the
far/near transmission with the 0.1 threshold and the knee."""
import os

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

F_MAX = 60e3


def log_image(a):
    """log10 grey scale over the data's own range: the fixed layers' zeros would swamp it."""
    logs = np.log10(np.where(a > 0, a, np.nan))
    lo, hi = np.nanpercentile(logs, [5, 99.9])
    return np.nan_to_num(logs, nan=lo), lo, hi


def write(directory, prefix, title, data, result, near, far, ratio):
    """Writes PREFIXfrequency_space.png, PREFIXdispersion.png and PREFIXtransmission.png;
    `data` holds freq, k, spec, disp; `result` is poly_spectra.measure's answer."""
    os.makedirs(directory, exist_ok=True)
    freq, k, spec, disp = data["freq"], data["k"], data["spec"], data["disp"]
    jm = freq <= F_MAX
    path = lambda name: os.path.join(directory, f"{prefix}{name}.png")  # noqa: E731

    fig, ax = plt.subplots(figsize=(6, 4))
    image, lo, hi = log_image(spec[jm])
    ax.pcolormesh(np.arange(spec.shape[1]), freq[jm] / 1e3, image, vmin=lo, vmax=hi,
                  shading="auto", cmap="gray_r")
    ax.set_xlabel("layer")
    ax.set_ylabel("f [kHz]")
    ax.set_title(f"<|F(f, z)|>, {title}")
    fig.savefig(path("frequency_space"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 4))
    image, lo, hi = log_image(disp[jm])
    ax.pcolormesh(k, freq[jm] / 1e3, image, vmin=lo, vmax=hi, shading="auto", cmap="gray_r")
    dots = np.isfinite(result["mean_k"]) & jm
    ax.plot(result["mean_k"][dots], freq[dots] / 1e3, ".", color="tab:red", ms=3,
            label="cut-off weighted mean k")
    fk = np.linspace(0, k.max(), 2)
    ax.plot(fk, result["cutoff_speed"] * fk / (2 * np.pi) / 1e3, "--", color="tab:blue", lw=1,
            label=f"slope {result['cutoff_speed']:.1f} m/s")
    ax.set_ylim(0, F_MAX / 1e3)
    ax.set_xlabel("k [rad/m]")
    ax.set_ylabel("f [kHz]")
    ax.set_title(f"<|F(f, k)|>, {title}")
    ax.legend(loc="upper left", fontsize=7)
    fig.savefig(path("dispersion"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 3.5))
    use = jm & (freq > 0) & (spec[:, near] > 0)
    ax.semilogy(freq[use] / 1e3, spec[use, far] / spec[use, near], "k-", lw=1)
    ax.axhline(ratio, color="tab:gray", ls=":", label=f"threshold {ratio}")
    ax.axvline(result["band_edge"] / 1e3, color="tab:blue", ls="--",
               label=f"band edge {result['band_edge'] / 1e3:.1f} kHz")
    ax.axvline(result["knee"] / 1e3, color="tab:red", ls="--",
               label=f"knee {result['knee'] / 1e3:.1f} kHz")
    ax.set_xlabel("f [kHz]")
    ax.set_ylabel(f"|F| layer {far} / layer {near}")
    ax.set_title(title)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path("transmission"), dpi=110)
    plt.close(fig)
    return [path(n) for n in ("frequency_space", "dispersion", "transmission")]
