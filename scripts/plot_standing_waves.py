#!/usr/bin/python3
"""Figures and tables of the standing-wave protocol (thesis 5.2, Figs. 5.10-5.17) from
mode files written by `granwave modes` (docs/file-format.md, "Mode files").

usage: plot_standing_waves.py --poly POLY.h5 --regular REGULAR.h5 --out DIR [--table]
           [--small POLY_SMALL.h5 --small-regular REGULAR_SMALL.h5]
           [--loose POLY_1E7.h5 --rest POLY_1E7_REST.h5]
           [--sensitivity RATES.h5 ...]

Writes into DIR:
  wavelength_time.png       Fig. 5.11: |A(kappa, t)| of the 15 mono-chromatic insertions
  frequency_wavelength.png  Fig. 5.12: frequency-mode image of kappa = 10 and the
                            superposition of all mono-chromatic runs, with the Bloch P branch
  spectrum_k15.png          Fig. 5.13: A^15(kappa) at 0, 1 and 40 steps; the breathing of
                            A^15(15, t)
  rates.png                 Fig. 5.14: b^i unscaled and scaled, b^i_j for kappa_i = 10, 20, 75,
                            c^i with c_hat kappa_i
  rates_per_packing.png     Fig. 5.15: the same per packing against the average
  inserted_waves.png        Figs. 5.10 and 5.16: the inserted profiles and the beat kappa = 2
  bichromatic.png           Fig. 5.17: the 8+10 image and A(kappa = 2, t) for poly-double,
                            poly-sum (8 and 10 apart) and regular-double
  regular_breathing.png     regular bar: measured mode frequency against the Bloch branch
  window_scan.png           c_hat against the fit window, for POLY.h5 and the --sensitivity files
  relaxation.png            with --loose and --rest: the residual motion of packings relaxed
                            only to E_kin/E_pot < 1e-7
  amplitude.png             with --small (the same packings at a smaller amplitude):
                            kappa = 20 and 75 and the beat at both amplitudes
With --table, prints the markdown tables of docs/validation.md to stdout; --sensitivity
adds c_hat of other mode files (e.g. other relaxations) and of refits of POLY.h5 (another
window, the t = 0 values subtracted, low mode numbers only).
"""
import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_modes(path):
    """The mode file as a dict of numpy arrays, one entry per set keyed by its label."""
    out = {"sets": {}}
    with h5py.File(path, "r") as f:
        kind = f.attrs.get("kind", "")
        if kind != "granwave_modes":
            print(f"plot_standing_waves: {path} is not a modes file (kind {kind or 'none'}); "
                  f"it reads the files of `granwave modes --out` (granwave_modes)",
                  file=sys.stderr)
            sys.exit(2)
        m = f["modes"]
        for key in ("early_time", "time", "frequency", "mode_number", "wavelength",
                    "lattice_frequency"):
            out[key] = m[key][:]
        out["attrs"] = dict(m.attrs)
        out["realizations"] = {k: m["realizations"][k][:] for k in m["realizations"]}
        field = m.attrs["fields"].split(",")[0]
        out["field"] = field
        for name in sorted(k for k in m if k.startswith("set_")):
            g = m[name]
            s = {"inserted": g["inserted"][:], "clapping": g["clapping_mean"][:]}
            for k in g[field]:
                s[k] = g[field][k][:]
            if "rates" in g:
                r = g["rates"]
                s["rates"] = dict(r.attrs)
                s["rates"]["into"] = r["into"][:]
                s["per"] = {k: r["per_realization"][k][:] for k in r["per_realization"]}
            out["sets"][g.attrs["label"]] = s
        if "superposition" in m:
            out["superposition"] = m["superposition"][field]["image"][:]
        if "linear_growth" in m:
            lg = m["linear_growth"]
            out["growth"] = dict(lg.attrs)
            for k in lg:
                out["growth"][k] = lg[k][:]
    return out


def mono(data):
    """Mono-chromatic sets in increasing mode number."""
    sets = [(int(s["inserted"][0]), s) for s in data["sets"].values() if len(s["inserted"]) == 1]
    return sorted(sets, key=lambda x: x[0])


def mode_image(ax, data, t, a, vmax, ticks=(1, 10, 25, 50, 75, 100)):
    """|A| [T, B] as an image over time and mode number, kappa labelled with its wavelength."""
    bands = data["attrs"]["bands"]
    ax.pcolormesh(t, np.arange(1, bands + 1), a.T, shading="nearest", cmap="gray_r", vmin=0,
                  vmax=vmax, rasterized=True)
    layers = data["attrs"]["layers"]
    ticks = [k for k in ticks if k <= bands]
    ax.set_yticks(ticks)
    ax.set_yticklabels(["%d (%.3g)" % (k, layers / k) for k in ticks], fontsize=6)
    ax.set_ylabel("kappa (wavelength [layers])", fontsize=7)
    ax.set_xlabel("t [ms]", fontsize=7)
    ax.tick_params(labelsize=6)


def wavelength_time(data, path):
    sets = mono(data)
    rows = int(np.ceil(len(sets) / 5))
    fig, axes = plt.subplots(rows, 5, figsize=(15, 3 * rows), squeeze=False)
    t = data["time"] * 1e3
    for ax, (kappa, s) in zip(axes.flat, sets):
        a = s["amplitude_mean"]
        mode_image(ax, data, t, a, np.percentile(a, 99.8))
        ax.set_title("inserted kappa = %d (lambda = %.3g layers)"
                     % (kappa, data["attrs"]["layers"] / kappa), fontsize=8)
    for ax in list(axes.flat)[len(sets):]:
        ax.axis("off")
    fig.suptitle("|A(kappa, t)| of the layer-mean %s, mean over %d packings (thesis Fig. 5.11)"
                 % (data["field"], len(data["realizations"]["seed"])))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def frequency_wavelength(data, path):
    f = data["frequency"] * 1e-3
    kappa = data["mode_number"]
    one = data["sets"]["10"]["image_mean"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, image, title in ((axes[0], one, "inserted kappa = 10 (lambda = 20 layers)"),
                             (axes[1], data["superposition"],
                              "superposition of all mono-chromatic insertions")):
        ax.imshow(image, origin="lower", aspect="auto", cmap="gray_r",
                  extent=[0.5, kappa[-1] + 0.5, f[0], f[-1]], vmin=0,
                  vmax=np.percentile(image, 99.9))
        ax.plot(kappa, data["lattice_frequency"] * 1e-3, "r-", lw=0.8,
                label="Bloch P branch, regular lattice")
        ax.set_ylim(0, 60)
        ax.set_xlabel("mode number kappa = L / lambda")
        ax.set_ylabel("f [kHz]")
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=7, loc="upper left")
    fig.suptitle("frequency-mode image (thesis Fig. 5.12), mean |F| over the packings")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def spectrum_k15(data, path):
    s = data["sets"]["15"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    kappa = data["mode_number"]
    dt = data["attrs"]["dt"]
    for step, style in ((0, "k-"), (1, "b-"), (40, "r-")):
        axes[0].semilogy(kappa, s["early_amplitude_mean"][step], style, lw=0.8,
                         label="t = %d steps (%.2g s)" % (step, step * dt))
    axes[0].set_xlabel("mode number kappa")
    axes[0].set_ylabel("A^15(kappa) [m/s]")
    axes[0].legend(fontsize=8)
    t = data["time"] * 1e3
    axes[1].plot(t, s["amplitude_mean"][:, 14], "k-", lw=0.8)
    axes[1].set_xlabel("t [ms]")
    axes[1].set_ylabel("A^15(15, t) [m/s]")
    f = s["inserted_frequency_mean"][0]
    axes[1].set_title("breathing at 2 x %.3g kHz (the mode oscillates at %.3g kHz)"
                      % (f * 1e-3, f * 1e-3), fontsize=9)
    fig.suptitle("inserted kappa = 15 (thesis Fig. 5.13)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def rates(data, path):
    sets = mono(data)
    k = np.array([kappa for kappa, _ in sets], float)
    decay = np.array([s["rates"]["decay"] for _, s in sets])
    unscaled = np.array([s["rates"]["decay_unscaled"] for _, s in sets])
    total = np.array([s["rates"]["sum_into"] for _, s in sets])
    c_i = np.array([s["rates"]["c_i"] for _, s in sets])
    c_err = np.array([s["rates"]["c_i_stderr"] for _, s in sets])
    c_hat = data["growth"]["c_hat"]
    bands = data["attrs"]["bands"]
    b_hat = np.sum(decay * k) / np.sum(k * k)
    fig, axes = plt.subplots(3, 2, figsize=(11, 11))
    ax = axes[0, 0]
    ax.loglog(k, unscaled, "ks")
    ax.set_xlabel("kappa_i")
    ax.set_ylabel("b^i unscaled [s^-2]")
    ax.set_title("without eq. 5.4: breathing included", fontsize=9)
    ax = axes[0, 1]
    ax.plot(k, decay, "ks", label="b^i (scaled, eq. 5.4)")
    ax.plot(k, total, "ro", mfc="none", ms=9, label="sum_j b^i_j")
    ax.plot(k, b_hat * k, "k--", lw=0.8, label="b_hat kappa_i, b_hat = %.3g" % b_hat)
    ax.plot(k, c_hat * k * (bands * (bands + 1) / 2 - k), "b:", lw=0.8,
            label="c_hat kappa_i (B(B+1)/2 - kappa_i)")
    ax.set_xlabel("kappa_i")
    ax.set_ylabel("b^i [s^-2]")
    ax.legend(fontsize=7)
    kappa = data["mode_number"]
    t10 = data["early_time"][10]
    for ax, inserted in zip((axes[1, 0], axes[1, 1], axes[2, 0]), ("10", "20", "75")):
        s = data["sets"][inserted]
        into = s["rates"]["into"]
        others = kappa != int(inserted)
        ax.plot(kappa[others], s["early_scaled"][10][others] / t10**2, "+", color="gray",
                label="A~(kappa_j, t) / t^2 at t = 10 steps")
        ax.plot(kappa[others], into[others], "k.", label="b^i_j, fit over the window")
        ax.plot(kappa, s["rates"]["c_i"] * kappa, "k--", lw=0.8,
                label="c^i kappa_j, c^i = %.3g" % s["rates"]["c_i"])
        ax.set_xlabel("kappa_j")
        ax.set_ylabel("b^i_j [s^-2]")
        ax.set_title("inserted kappa_i = %s" % inserted, fontsize=9)
        ax.legend(fontsize=7)
    ax = axes[2, 1]
    ax.errorbar(k, c_i, yerr=c_err, fmt="ks", ms=4, label="c^i")
    for kappa_i in (10, 20, 75):
        j = np.where(k == kappa_i)[0]
        if len(j):
            ax.plot(k[j], c_i[j], "ro", mfc="none", ms=10)
    ax.plot(k, c_hat * k, "k--", lw=0.8, label="c_hat kappa_i, c_hat = %.3g s^-2" % c_hat)
    ax.set_xlabel("kappa_i")
    ax.set_ylabel("c^i [s^-2]")
    ax.legend(fontsize=7)
    fig.suptitle("early-time rates over steps %d..%d (thesis Fig. 5.14), mean of %d packings"
                 % (data["attrs"]["fit_first"], data["attrs"]["fit_last"],
                    len(data["realizations"]["seed"])))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def rates_per_packing(data, path):
    sets = mono(data)
    k = np.array([kappa for kappa, _ in sets], float)
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    for ax, key, label in ((axes[0, 0], "decay_unscaled", "b^i unscaled"),
                           (axes[0, 1], "decay", "b^i scaled"),
                           (axes[1, 1], "c_i", "c^i")):
        per = np.array([s["per"][key] for _, s in sets])  # [sets, R]
        for r in range(per.shape[1]):
            ax.plot(k, per[:, r], "+", color="gray", label="per packing" if r == 0 else None)
        ax.plot(k, [s["rates"][key] for _, s in sets], "ks", ms=4, label="average spectra")
        ax.set_xlabel("kappa_i")
        ax.set_ylabel(label + " [s^-2]")
        ax.legend(fontsize=7)
    axes[0, 0].set_yscale("log")
    axes[0, 0].set_xscale("log")
    s = data["sets"]["20"]
    kappa = data["mode_number"]
    into = s["per"]["into"]
    for r in range(into.shape[0]):
        axes[1, 0].plot(kappa, into[r], ".", color="gray", ms=2,
                        label="per packing" if r == 0 else None)
    axes[1, 0].plot(kappa, s["rates"]["into"], "k-", lw=0.8, label="average spectra")
    axes[1, 0].set_xlabel("kappa_j")
    axes[1, 0].set_ylabel("b^20_j [s^-2]")
    axes[1, 0].legend(fontsize=7)
    fig.suptitle("per packing against the average of |F| (thesis Fig. 5.15)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def inserted_waves(data, path):
    layers = data["attrs"]["layers"]
    z = np.arange(layers) + 0.5
    fig, axes = plt.subplots(2, 1, figsize=(9, 5.5))
    for kappa in (1, 2, 4, 20):
        axes[0].plot(z, np.sin(2 * np.pi * kappa * z / layers), lw=0.8, label="kappa = %d" % kappa)
    axes[0].set_title("inserted profiles v_z / amplitude at the layer centres (thesis Fig. 5.10)",
                      fontsize=9)
    axes[0].legend(fontsize=7, ncol=4)
    both = np.sin(2 * np.pi * 8 * z / layers) + np.sin(2 * np.pi * 10 * z / layers)
    axes[1].plot(z, both, "k-", lw=0.8, label="kappa = 8 + 10")
    axes[1].plot(z, 2 * np.cos(2 * np.pi * z / layers), "k:", label="envelope: kappa = 10 - 8 = 2")
    axes[1].set_title("bi-chromatic insertion and its beat (thesis Fig. 5.16)", fontsize=9)
    axes[1].set_xlabel("layer")
    axes[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def bichromatic(poly, regular, path):
    t = poly["time"] * 1e3
    s = poly["sets"]["8+10"]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    a = s["amplitude_mean"]
    mode_image(axes[0], poly, t, a, np.percentile(a, 99.8) * 0.2, ticks=(1, 2, 5, 8, 10, 15, 18, 20, 25, 30))
    axes[0].set_ylim(0.5, 30.5)
    axes[0].set_title("inserted kappa = 8 + 10 (lambda = 25 and 20 layers); grey scale "
                      "saturated at a fifth", fontsize=8)
    double = a[:, 1]
    summed = poly["sets"]["8"]["amplitude_mean"][:, 1] + poly["sets"]["10"]["amplitude_mean"][:, 1]
    reg = regular["sets"]["8+10"]["amplitude_mean"][:, 1]
    axes[1].plot(t, double, "k-", lw=1, label="poly-double (mean %.2e)" % double.mean())
    axes[1].plot(t, summed, "k:", lw=1, label="poly-sum, 8 and 10 apart (mean %.2e)" % summed.mean())
    axes[1].plot(regular["time"] * 1e3, reg, "b-", lw=2.5,
                 label="regular-double (mean %.2e)" % reg.mean())
    axes[1].set_xlabel("t [ms]")
    axes[1].set_ylabel("A(kappa = 2, t) [m/s]")
    axes[1].set_title("the beat kappa = 10 - 8 = 2 (lambda = 100 layers)", fontsize=9)
    axes[1].legend(fontsize=7)
    fig.suptitle("bi-chromatic insertion (thesis Fig. 5.17), mean over %d packings"
                 % len(poly["realizations"]["seed"]))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def regular_breathing(regular, path):
    sets = mono(regular)
    k = np.array([kappa for kappa, _ in sets])
    measured = np.array([s["inserted_frequency_mean"][0] for _, s in sets])
    bloch = regular["lattice_frequency"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(regular["mode_number"], bloch * 1e-3, "r-", lw=0.8, label="Bloch P branch")
    ax.plot(k, measured * 1e-3, "ks", ms=4, label="DEM: zero crossings of the inserted mode")
    ax.set_xlabel("mode number kappa")
    ax.set_ylabel("f [kHz]")
    ax.set_title("regular bar: each inserted mode oscillates at omega(k)/2 pi "
                 "(|A| breathes at twice that)", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def through_origin(x, y):
    """Least squares y = b x without intercept, as granwave's rate fits."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    return np.sum(x * y) / np.sum(x * x)


def refit_c_hat(data, first=None, last=None, subtract_start=False, largest=None):
    """c_hat from the averaged early spectra of `data`, refitted in Python: window
    first..last (default the file's), optionally A~(t) - A~(0) instead of A~(t), and only
    inserted modes up to `largest`."""
    first = data["attrs"]["fit_first"] if first is None else first
    last = data["attrs"]["fit_last"] if last is None else last
    t2 = data["early_time"][first:last + 1] ** 2
    kappa = data["mode_number"]
    ks, cs = [], []
    for k, s in mono(data):
        if largest is not None and k > largest:
            continue
        y = s["early_scaled"][first:last + 1]
        if subtract_start:
            y = y - s["early_scaled"][0]
        b = np.array([through_origin(t2, y[:, j]) for j in range(y.shape[1])])
        others = kappa != k
        ks.append(k)
        cs.append(through_origin(kappa[others], b[others]))
    return through_origin(ks, cs)


def describe(path):
    return "amplitude %s m/s, relaxed to E_kin/E_pot < %.3g, sine on the %s z" % (
        amplitude_of(path), float(relax_of(path)), input_value(path, "source", "standing_wave_z")
        .strip("'\""))


def window_scan(poly, others, path):
    """c_hat against the last step of the fit window (first = 1)."""
    lasts = [5, 10, 15, 20, 25, 30, 40, 50, 60, 75, 100]
    lasts = [n for n in lasts if n < len(poly["early_time"])]
    fig, ax = plt.subplots(figsize=(8, 5))
    ax.plot(lasts, [refit_c_hat(poly, last=n) for n in lasts], "ks-", label="protocol")
    ax.plot(lasts, [refit_c_hat(poly, last=n, subtract_start=True) for n in lasts], "k^:",
            label="protocol, A~(t) - A~(0) fitted")
    ax.plot(lasts, [refit_c_hat(poly, last=n, largest=25) for n in lasts], "kv--",
            label="protocol, inserted kappa <= 25 only")
    for k, (file, data) in enumerate(others):
        ax.plot(lasts, [refit_c_hat(data, last=n) for n in lasts], "o-", color="C%d" % k,
                ms=4, lw=0.8, label=describe(file))
    ax.axhspan(3.4e4, 3.5e4, color="orange", alpha=0.3, label="thesis: 3.4e4 - 3.5e4")
    ax.axvline(poly["attrs"]["fit_last"], color="gray", lw=0.5)
    ax.set_xlabel("last step of the fit window (first step 1; dt = %.2g s)" % poly["attrs"]["dt"])
    ax.set_ylabel("c_hat [s^-2]")
    ax.set_title("c_hat of the mean spectra of %d packings against the fit window"
                 % len(poly["realizations"]["seed"]), fontsize=10)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def sensitivity(poly, others):
    print("| variant | c_hat [s^-2] |")
    print("|---|---|")
    print("| protocol (granwave, averaged spectra) | %.3e |" % poly["growth"]["c_hat"])
    print("| refit in Python, same window | %.3e |" % refit_c_hat(poly))
    print("| window 5..50 steps (thesis Fig. 5.14 caption) | %.3e |" % refit_c_hat(poly, first=5))
    print("| window 1..25 steps | %.3e |" % refit_c_hat(poly, last=25))
    print("| A~(t) - A~(0) fitted (the t = 0 leakage removed) | %.3e |"
          % refit_c_hat(poly, subtract_start=True))
    print("| inserted kappa <= 25 only | %.3e |" % refit_c_hat(poly, largest=25))
    for path in others:
        d = read_modes(path)
        per = d["growth"]["c_hat_per_realization"]
        print("| %s (%s): c_hat; per-packing mean ± std | %.3e; %.3e ± %.1e |"
              % (os.path.basename(path), describe(path), d["growth"]["c_hat"], per.mean(),
                 per.std(ddof=1) if len(per) > 1 else 0.0))


def input_value(path, table, key):
    with h5py.File(path, "r") as f:
        text = f.attrs["input"]
    section = None
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("["):
            section = line.strip("[]")
        elif section == table and line.split("=")[0].strip() == key:
            return line.split("=", 1)[1].strip()
    return "?"


def amplitude_of(path):
    return input_value(path, "source", "amplitude")


def relax_of(path):
    return input_value(path, "relax", "ekin_epot_ratio")


def amplitude_figure(poly, small, regular, small_regular, path):
    fig, axes = plt.subplots(2, 3, figsize=(15, 8))
    t = poly["time"] * 1e3
    for row, (data, name) in enumerate(((poly, poly["amp"]), (small, small["amp"]))):
        for col, kappa in enumerate(("20", "75")):
            a = data["sets"][kappa]["amplitude_mean"]
            mode_image(axes[row, col], data, t, a, np.percentile(a, 99.8))
            axes[row, col].set_title("kappa = %s, amplitude %s m/s: %.0f contact openings and "
                                     "closings" % (kappa, name, data["sets"][kappa]["clapping"][-1]),
                                     fontsize=8)
        d = data["sets"]["8+10"]["amplitude_mean"][:, 1]
        s = data["sets"]["8"]["amplitude_mean"][:, 1] + data["sets"]["10"]["amplitude_mean"][:, 1]
        reg = (regular if row == 0 else small_regular)["sets"]["8+10"]["amplitude_mean"][:, 1]
        scale = float(name)
        ax = axes[row, 2]
        ax.plot(t, d / scale, "k-", lw=1, label="poly-double")
        ax.plot(t, s / scale, "k:", lw=1, label="poly-sum")
        ax.plot(t, reg / scale, "b-", lw=2.5, label="regular-double")
        ax.set_xlabel("t [ms]")
        ax.set_ylabel("A(kappa = 2, t) / amplitude")
        ax.set_title("beat of 8 + 10 at amplitude %s m/s" % name, fontsize=9)
        ax.legend(fontsize=7)
    fig.suptitle("the same 8 packings at two amplitudes")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def relaxation_figure(poly, loose, rest, path):
    """kappa = 20 and 75 from packings relaxed to 1e-7 and to the protocol's depth, and the
    longest wave kappa = 1, also with nothing inserted."""
    fig, axes = plt.subplots(2, 3, figsize=(15, 8))
    t = poly["time"] * 1e3
    for row, (data, name) in enumerate(((loose, "E_kin/E_pot < 1e-7"),
                                        (poly, "E_kin/E_pot < 1e-12 (protocol)"))):
        for col, kappa in enumerate(("20", "75")):
            a = data["sets"][kappa]["amplitude_mean"]
            mode_image(axes[row, col], data, t, a, np.percentile(a, 99.8))
            axes[row, col].set_title("kappa = %s, relaxed to %s" % (kappa, name), fontsize=8)
    ax = axes[0, 2]
    ax.plot(t, rest["sets"]["20"]["amplitude_mean"][:, 0], "k-", lw=1,
            label="relaxed to 1e-7, nothing inserted")
    ax.plot(t, loose["sets"]["20"]["amplitude_mean"][:, 0], "r:", lw=1,
            label="relaxed to 1e-7, kappa = 20 inserted")
    ax.plot(t, poly["sets"]["20"]["amplitude_mean"][:, 0], "b-", lw=1,
            label="relaxed to 1e-12, kappa = 20 inserted")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("A(kappa = 1, t) [m/s]")
    ax.set_title("the longest wave", fontsize=9)
    ax.legend(fontsize=7)
    axes[1, 2].axis("off")
    fig.suptitle("residual motion of packings relaxed to the thesis's E_kin/E_pot < 1e-7 "
                 "(amplitude 0.01 m/s, mean of 8 packings)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def tables(poly, regular):
    sets = mono(poly)
    g = poly["growth"]
    per = g["c_hat_per_realization"]
    seeds = poly["realizations"]["seed"]
    print("| kappa_i | b^i [s^-2] | sum_j b^i_j | b^i unscaled | c^i [s^-2] | c^i / kappa_i |"
          " c^i spread over packings (std) | clapping at the end |")
    print("|---|---|---|---|---|---|---|---|")
    for kappa, s in sets:
        r = s["rates"]
        spread = np.std(s["per"]["c_i"], ddof=1) if len(seeds) > 1 else 0.0
        print("| %d | %.3e | %.3e | %.3e | %.3e ± %.1e | %.3e | %.2e | %.0f |"
              % (kappa, r["decay"], r["sum_into"], r["decay_unscaled"], r["c_i"],
                 r["c_i_stderr"], r["c_i"] / kappa, spread, s["clapping"][-1]))
    print()
    print("c_hat (averaged spectra) = %.4e ± %.2e s^-2 (fit standard error)"
          % (g["c_hat"], g["c_hat_stderr"]))
    print("c_hat per packing: mean %.4e, std %.2e, min %.4e, max %.4e s^-2 over %d packings "
          "(seeds %s)" % (per.mean(), per.std(ddof=1) if len(per) > 1 else 0.0, per.min(),
                          per.max(), len(per), ", ".join("%d" % x for x in seeds)))
    print("coordination numbers: %s" % ", ".join(
        "%.3f" % c for c in poly["realizations"]["coordination_number"]))
    print()
    print("| kappa | DEM frequency [Hz] | Bloch P [Hz] | relative difference |")
    print("|---|---|---|---|")
    for kappa, s in mono(regular):
        f = s["inserted_frequency_mean"][0]
        b = regular["lattice_frequency"][kappa - 1]
        print("| %d | %.2f | %.2f | %+.1e |" % (kappa, f, b, f / b - 1))
    if "8+10" in poly["sets"] and "8+10" in regular["sets"]:
        d = poly["sets"]["8+10"]["amplitude_mean"][:, 1].mean()
        s = (poly["sets"]["8"]["amplitude_mean"][:, 1]
             + poly["sets"]["10"]["amplitude_mean"][:, 1]).mean()
        r = regular["sets"]["8+10"]["amplitude_mean"][:, 1].mean()
        print()
        print("beat kappa = 2, time mean of A over the run: poly-double %.3e, poly-sum %.3e, "
              "regular-double %.3e m/s" % (d, s, r))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--poly", required=True)
    parser.add_argument("--regular", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--table", action="store_true")
    parser.add_argument("--small")
    parser.add_argument("--small-regular")
    parser.add_argument("--loose", help="mode file from packings relaxed to 1e-7 (sets 20, 75)")
    parser.add_argument("--rest", help="the same packings with nothing inserted (set 20)")
    parser.add_argument("--sensitivity", nargs="*", default=[])
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    poly, regular = read_modes(args.poly), read_modes(args.regular)
    wavelength_time(poly, os.path.join(args.out, "wavelength_time.png"))
    frequency_wavelength(poly, os.path.join(args.out, "frequency_wavelength.png"))
    spectrum_k15(poly, os.path.join(args.out, "spectrum_k15.png"))
    rates(poly, os.path.join(args.out, "rates.png"))
    rates_per_packing(poly, os.path.join(args.out, "rates_per_packing.png"))
    inserted_waves(poly, os.path.join(args.out, "inserted_waves.png"))
    bichromatic(poly, regular, os.path.join(args.out, "bichromatic.png"))
    regular_breathing(regular, os.path.join(args.out, "regular_breathing.png"))
    if args.small:
        small, small_regular = read_modes(args.small), read_modes(args.small_regular)
        poly["amp"], small["amp"] = amplitude_of(args.poly), amplitude_of(args.small)
        amplitude_figure(poly, small, regular, small_regular,
                         os.path.join(args.out, "amplitude.png"))
    if args.loose:
        loose, rest = read_modes(args.loose), read_modes(args.rest)
        relaxation_figure(poly, loose, rest, os.path.join(args.out, "relaxation.png"))
    others = [(path, read_modes(path)) for path in args.sensitivity]
    window_scan(poly, others, os.path.join(args.out, "window_scan.png"))
    if args.table:
        tables(poly, regular)
        if args.small:
            d = small["sets"]["8+10"]["amplitude_mean"][:, 1].mean()
            s = (small["sets"]["8"]["amplitude_mean"][:, 1]
                 + small["sets"]["10"]["amplitude_mean"][:, 1]).mean()
            r = small_regular["sets"]["8+10"]["amplitude_mean"][:, 1].mean()
            print("at amplitude %s: poly-double %.3e, poly-sum %.3e, regular-double %.3e m/s"
                  % (small["amp"], d, s, r))
        print()
        sensitivity(poly, args.sensitivity)


if __name__ == "__main__":
    main()
