#!/usr/bin/python3
"""DEM dispersion images with the Bloch branches overlaid (thesis Fig. 3.6).

plot_lattice_overlay.py LATTICE.h5 OUT.png TITLE ANALYSIS.h5:FIELD [ANALYSIS.h5:FIELD ...]

LATTICE.h5 is a `granwave lattice` file; each ANALYSIS.h5 is the analysis file
`granwave analyze RUN.h5 --field FIELD` wrote (RUN.analysis.h5; its newest dispersion
image for FIELD, /analysis/FIELD/latest/dispersion). One panel per image: log amplitude
over k (rad/m, both signs) and f >= 0, the six Bloch branches drawn at +k and -k
(omega(-k) = omega(k)).
"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

STYLE = {"P": ("C0", "-"), "S": ("C3", "--"), "R_s": ("C2", ":"), "R_p": ("C1", "-.")}


def refuse(message):
    """Bad input: the message on stderr, exit status 2 (as granwave's own tools)."""
    print(message, file=sys.stderr)
    sys.exit(2)


def kind(f):
    """The file's root kind; files of older builds had "lattice" or none."""
    k = f.attrs.get("kind", "")
    k = k.decode() if isinstance(k, bytes) else str(k)
    return "granwave_lattice" if k == "lattice" else k


def dispersion_group(path, field):
    """The newest dispersion image for `field` in an analysis file."""
    f = h5py.File(path, "r")
    if kind(f) != "granwave_analysis":
        refuse(f"plot_lattice_overlay: {path} is not an analysis file (kind "
                 f"{kind(f) or 'none'}): give the RUN.analysis.h5 `granwave analyze` wrote")
    name = f"analysis/{field}/latest/dispersion"
    if name not in f:
        refuse(f"plot_lattice_overlay: {path} has no /{name}: run "
                 f"`granwave analyze RUN.h5 --field {field}` first")
    return f, f[name]


def main(lattice_path, out, title, images):
    with h5py.File(lattice_path, "r") as f:
        if kind(f) != "granwave_lattice":
            refuse(f"plot_lattice_overlay: {lattice_path} is not a lattice file (kind "
                     f"{kind(f) or 'none'}): give the file of `granwave lattice --out`")
        g = f["lattice"]
        k, freq, labels = g["k"][:], g["frequency"][:], g.attrs["labels"].split()
    fig, axes = plt.subplots(1, len(images), figsize=(5.2 * len(images), 4.2), squeeze=False)
    for ax, spec in zip(axes[0], images):
        path, field = spec.rsplit(":", 1)
        f, d = dispersion_group(path, field)
        with f:
            fr, kk, amp = d["frequency"][:], d["angular_wavenumber"][:], d["amplitude"][:]
        # Up to a little above the highest branch; the grey scale spans three decades
        # below the 99.9th percentile, so a drift at (0, 0) does not wash the image out.
        keep = (fr >= 0) & (fr <= 1.15 * freq.max())
        level = np.log10(amp[keep] + 1e-300)
        top = np.percentile(level, 99.9)
        ax.pcolormesh(kk, fr[keep] / 1e3, level, cmap="Greys", vmin=top - 3, vmax=top,
                      shading="nearest")
        drawn = set()
        for b, name in enumerate(labels):
            colour, line = STYLE.get(name, ("k", "-"))
            for sign in (1, -1):
                ax.plot(sign * k, freq[:, b] / 1e3, line, color=colour, lw=1.2,
                        label=name if (name not in drawn and sign == 1) else None)
            drawn.add(name)
        ax.set_xlim(-k[-1], k[-1])
        ax.set_ylim(0, 1.1 * freq.max() / 1e3)
        ax.set_xlabel("k [rad/m]")
        ax.set_ylabel("f [kHz]")
        ax.set_title(f"{field}")
        ax.legend(fontsize=7, loc="upper right")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:])
