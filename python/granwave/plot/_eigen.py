"""Figures of a granwave eigen file (granwave eigen ... --out FILE.h5) for granwave-plot.

  dos.png              density of states (histogram of the mode frequencies, or the DOS
                       estimate); with --compare a second eigen file side by side
                       (regular vs polydisperse, thesis Fig. 5.20)
  dos_counts.png       for a DOS estimate: the estimated and exact eigenvalue counts
                       below the check frequencies
  eigen_dispersion.png the dispersion image R^2(N_l, f) of the longitudinal (z) and
                       transverse (x) eigenvector components (eqs. 5.17-5.18); with
                       --transient RUN.h5 the 2D FFT of the same packing's v_z and v_x
                       next to it (thesis Fig. 5.21)
"""
import os

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_eigen(path):
    out = {"path": path}
    with h5py.File(path, "r") as f:
        g = f["eigen"]
        out["complete"] = int(f.attrs.get("complete", 0)) == 1
        out["method"] = g.attrs["method"]
        if isinstance(out["method"], bytes):
            out["method"] = out["method"].decode()
        out["frequency"] = g["frequency"][:]
        out["n_dofs"] = int(g.attrs["n_dofs"])
        d = g["dos"]
        out["dos_edges"], out["dos_counts"] = d["edges"][:], d["counts"][:]
        out["check_f"] = d["check_frequency"][:]
        out["check_exact"] = d["check_exact_count"][:]
        out["check_estimate"] = d["check_estimated_count"][:]
        if "dispersion" in g:
            p = g["dispersion"]
            out["disp_edges"] = p["frequency_edges"][:]
            out["image_l"] = p["image_longitudinal"][:]
            out["image_t"] = p["image_transverse"][:]
            out["length"] = float(p.attrs["length"])
    return out


def label_of(e):
    return f"{os.path.basename(e['path'])} ({e['method']}, {e['n_dofs']} DOFs)"


def plot_dos(files, out):
    fig, axes = plt.subplots(1, len(files), figsize=(6 * len(files), 4.2), squeeze=False)
    for ax, e in zip(axes[0], files):
        edges = e["dos_edges"] * 1e-3
        ax.bar(edges[:-1], e["dos_counts"], width=np.diff(edges), align="edge", color="tab:blue")
        ax.set_xlabel("frequency [kHz]")
        ax.set_ylabel("modes per bin")
        ax.set_title(label_of(e), fontsize=9)
    fig.tight_layout()
    path = os.path.join(out, "dos.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_counts(e, out):
    fig, ax = plt.subplots(figsize=(6, 4.2))
    centres = np.concatenate([[0.0], np.cumsum(e["dos_counts"])])
    ax.plot(e["dos_edges"] * 1e-3, centres, label=f"cumulative DOS ({e['method']})")
    ax.plot(e["check_f"] * 1e-3, e["check_exact"], "o", mfc="none", label="exact count (inertia)")
    ax.set_xlabel("frequency [kHz]")
    ax.set_ylabel("eigenvalues below f")
    ax.legend()
    fig.tight_layout()
    path = os.path.join(out, "dos_counts.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def transient_images(run_path):
    """|2D FFT| over (time, layer) of v_z and v_x, on mode numbers N_l = 1..L/2."""
    with h5py.File(run_path, "r") as f:
        t = f["signals"]["time"][:]
        images = []
        for field in ("v_z", "v_x"):
            data = f["signals"][field][:]
            data = data - data.mean(axis=0)
            spectrum = np.abs(np.fft.fft2(data))[: len(t) // 2 + 1]
            n_layers = data.shape[1]
            images.append(spectrum[:, 1 : n_layers // 2 + 1])
    freq = np.fft.rfftfreq(len(t), t[1] - t[0])
    return freq, images


def plot_dispersion(e, out, transient=None):
    panels = [("longitudinal (z)", e["image_l"]), ("transverse (x)", e["image_t"])]
    extra = []
    if transient:
        freq, images = transient_images(transient)
        extra = [("2D FFT of v_z, " + os.path.basename(transient), freq, images[0]),
                 ("2D FFT of v_x, " + os.path.basename(transient), freq, images[1])]
    columns = len(panels) + len(extra)
    fig, axes = plt.subplots(1, columns, figsize=(4.2 * columns, 4.5), squeeze=False)
    n_l = e["image_l"].shape[1]
    f_top = e["disp_edges"][-1] * 1e-3
    for ax, (title, image) in zip(axes[0], panels):
        shown = np.sqrt(image)
        # The few bins at the zone boundary (N_l = L/2, where every alternating-layer mode
        # projects) would otherwise set the colour scale alone.
        top = np.percentile(shown, 99.5) or shown.max() or 1.0
        ax.imshow(shown, aspect="auto", origin="lower", cmap="viridis", vmin=0.0, vmax=top,
                  extent=[0.5, n_l + 0.5, 0.0, f_top])
        ax.set_xlabel("mode number N_l (wavelength L/N_l)")
        ax.set_ylabel("frequency [kHz]")
        ax.set_title("eigenmodes, " + title, fontsize=9)
    for ax, (title, freq, image) in zip(axes[0][len(panels):], extra):
        keep = freq * 1e-3 <= f_top
        ax.imshow(np.log10(image[keep] + 1e-30 * image.max()), aspect="auto", origin="lower",
                  cmap="viridis", extent=[0.5, image.shape[1] + 0.5, 0.0, freq[keep][-1] * 1e-3],
                  vmin=np.log10(image.max()) - 3, vmax=np.log10(image.max()))
        ax.set_xlabel("mode number N_l")
        ax.set_ylabel("frequency [kHz]")
        ax.set_title(title, fontsize=9)
    fig.tight_layout()
    path = os.path.join(out, "eigen_dispersion.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def main(args):
    os.makedirs(args.out, exist_ok=True)
    files = [read_eigen(args.file)] + ([read_eigen(args.compare)] if args.compare else [])
    for e in files:
        if not e["complete"]:
            print(f"granwave-plot: warning: {e['path']} is incomplete")
    written = [plot_dos(files, args.out)]
    if files[0]["method"] == "dos" or len(files[0]["check_f"]):
        written.append(plot_counts(files[0], args.out))
    if "image_l" in files[0]:
        written.append(plot_dispersion(files[0], args.out, args.transient))
    for p in written:
        print(f"granwave-plot: wrote {p}")
    return 0
