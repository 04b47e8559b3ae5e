"""Figures of scripts/eigen_compare.py (docs/validation.md, "Eigenmodes against transient
runs"): ridges.png (eigen and transient ridges on the Bloch branches, over the run's
2D FFT), dos_power.png (DOS, visible DOS and the run's power spectrum, normalised),
localisation.png (participation ratio against frequency, the far/near ratio beside it)."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def _save(fig, out, name):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def _ridges(out, e, curves):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.5))
    f_top = 1.05e-3 * e["frequency"].max()
    for ax, (branch, (n_l, fe, de, ft, dt, fb, freq, image)) in zip(axes, curves.items()):
        keep = freq * 1e-3 <= f_top
        shown = np.log10(image[keep] + 1e-30 * image.max())
        ax.imshow(shown, aspect="auto", origin="lower", cmap="Greys",
                  vmin=shown.max() - 4, vmax=shown.max(),
                  extent=[0.5, len(n_l) + 0.5, 0.0, freq[keep][-1] * 1e-3])
        ax.plot(n_l, fb * 1e-3, "-", color="tab:blue", label=f"Bloch {branch}")
        ax.plot(n_l[de], fe[de] * 1e-3, "o", ms=3, mfc="none", color="tab:red",
                label="eigen ridge")
        ax.plot(n_l[dt], ft[dt] * 1e-3, "x", ms=3, color="tab:green", label="transient ridge")
        ax.set_xlabel("mode number N_l (k = 2 pi N_l / L)")
        ax.set_ylabel("frequency [kHz]")
        ax.set_title(f"{branch}: {'v_z, longitudinal' if branch == 'P' else 'v_x, transverse'}",
                     fontsize=9)
        ax.legend(fontsize=8, loc="lower right")
    return _save(fig, out, "ridges.png")


def _dos(out, dos_curves):
    centres, (counts, visible, power) = dos_curves
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.plot(centres * 1e-3, counts, drawstyle="steps-mid", label="DOS (all modes)")
    ax.plot(centres * 1e-3, visible, drawstyle="steps-mid", label="DOS seen by layer means")
    ax.plot(centres * 1e-3, power, drawstyle="steps-mid", label="transient power (v_z, v_x)")
    ax.set_xlabel("frequency [kHz]")
    ax.set_ylabel("share per bin")
    ax.legend(fontsize=8)
    return _save(fig, out, "dos_power.png")


def _localisation(out, e, loc, loc_curves):
    mean, freq, far_near = loc_curves
    centres = 0.5 * (e["edges"][1:] + e["edges"][:-1])
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.plot(e["frequency"] * 1e-3, e["pr"], ".", ms=1, color="0.6", label="PR of each mode")
    ax.plot(centres * 1e-3, mean, "-", color="tab:red", label="binned mean")
    ax.axhline(loc["fraction"] * loc["reference_median_pr"], ls=":", color="k",
               label=f"{loc['fraction']} x regular median")
    if np.isfinite(loc["localisation_frequency_hz"]):
        ax.axvline(loc["localisation_frequency_hz"] * 1e-3, color="tab:red", ls="--")
    ax.axvline(loc["transmitted_band_hz"] * 1e-3, color="tab:green", ls="--",
               label="transmitted band edge")
    ax.set_xlabel("frequency [kHz]")
    ax.set_ylabel("participation ratio")
    ax.set_ylim(0, 1)
    twin = ax.twinx()
    keep = freq <= e["frequency"].max()
    twin.semilogy(freq[keep] * 1e-3, far_near[keep], color="tab:green", lw=0.8)
    twin.set_ylabel(f"far/near |F| (layers {loc['far_layer']}/{loc['near_layer']})")
    ax.legend(fontsize=8, loc="upper right")
    return _save(fig, out, "localisation.png")


def write_figures(out, e, curves, dos_curves, loc, loc_curves):
    os.makedirs(out, exist_ok=True)
    return [_ridges(out, e, curves), _dos(out, dos_curves), _localisation(out, e, loc, loc_curves)]
