"""Figures of the products of `granwave analyze` (docs/analysis.md "Figures")."""
import numpy as np

from ._common import edges_extent, label, log_image, plt, save, units_of


def _continuum_speed(a, field):
    return a.attrs["stiffness_vp_z"] if field.endswith("z") else a.attrs["stiffness_vs_z"]


def plot_dispersion(a, field, out, written):
    f = a["dispersion_frequency"].values
    k = a["angular_wavenumber"].values
    keep = f >= 0
    fig, ax = plt.subplots(figsize=(8, 5.5))
    k_lo, k_hi = edges_extent(k)
    df = f[1] - f[0] if len(f) > 1 else 1.0
    amp = a["dispersion_amplitude"].values
    im = ax.imshow(log_image(amp[keep]), aspect="auto", origin="lower", cmap="gray_r",
                   extent=[k_lo, k_hi, -df / 2e3, f[keep][-1] / 1e3 + df / 2e3])
    fig.colorbar(im, ax=ax, label=f"log10 |F(f, k)| [log10({units_of(a['dispersion_amplitude'], 'field s m')})]")
    ridge = a["dispersion_ridge_omega"].values
    pos = k > 0
    ax.plot(k[pos], ridge[pos] / (2e3 * np.pi), "r.", ms=4,
            label="ridge $\\omega_{max}(k)$, $\\phi$=%g" % a.attrs["dispersion_phi"])
    kk = np.linspace(0.0, k[-1], 300)
    spacing = a.attrs["layer_spacing"]
    omega0 = a.attrs["dispersion_omega0"]
    if np.isfinite(omega0):  # NaN when analyze refused the sine fit (the ridge is no sine)
        ax.plot(kk, omega0 * np.abs(np.sin(kk * spacing / 2)) / (2e3 * np.pi), "c-", lw=1,
                label="fit $\\omega_0 \\sin(k l_0/2)$, $\\omega_0$ = %.4g rad/s" % omega0)
    theory = a.attrs["dispersion_omega0_theory"]
    if np.isfinite(theory):
        ax.plot(kk, theory * np.abs(np.sin(kk * spacing / 2)) / (2e3 * np.pi), "y--", lw=1,
                label="theory $2V/l_0$ = %.4g rad/s" % theory)
    if "dispersion_mean_wavenumber" in a:
        mk, mf = a["dispersion_mean_wavenumber"].values, a["mean_frequency"].values
        ok = np.isfinite(mk)
        if ok.any():
            ax.plot(2 * np.pi * mk[ok], mf[ok] / 1e3, "o", mfc="white", mec="k", ms=3, mew=0.5,
                    label="cut-off weighted mean k")
    ax.set_xlabel("wave number k [rad/m]")
    ax.set_ylabel("frequency f [kHz]")
    top = ax.secondary_xaxis("top", functions=(lambda x: x / (2 * np.pi), lambda x: 2 * np.pi * x))
    top.set_xlabel("1/$\\lambda$ [1/m]")
    if np.isfinite(omega0):
        ax.set_ylim(0, min(f[keep][-1] / 1e3, 1.3 * max(omega0, 1.0) / (2e3 * np.pi)))
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title(f"dispersion relation of {field} (layers {a.attrs['dispersion_first_layer']}.."
                 f"{a.attrs['dispersion_last_layer']}, t < {a.attrs['window_end'] * 1e3:.3g} ms)", fontsize=10)
    save(fig, out, f"dispersion_{field}.png", written)


def plot_frequency_space(a, field, layer_z, out, written):
    f = a["spectrum_frequency"].values
    p = a["frequency_space_power"].values
    fig, ax = plt.subplots(figsize=(8, 5))
    z_lo, z_hi = edges_extent(layer_z) if layer_z is not None else (-0.5, p.shape[1] - 0.5)
    im = ax.imshow(log_image(p), aspect="auto", origin="lower", cmap="gray_r",
                   extent=[z_lo, z_hi, 0, f[-1] / 1e3])
    fig.colorbar(im, ax=ax, label="log10 power |A(f)|$^2$")
    if "dispersion_omega0" in a.attrs and np.isfinite(a.attrs["dispersion_omega0"]):
        ax.set_ylim(0, min(f[-1] / 1e3, 1.3 * a.attrs["dispersion_omega0"] / (2e3 * np.pi)))
    ax.set_xlabel("layer position z [m]" if layer_z is not None else "layer index")
    ax.set_ylabel("frequency f [kHz]")
    ax.set_title(f"frequency-space diagram of {field} (whole record)")
    save(fig, out, f"frequency_space_{field}.png", written)


def _srt_signals(ax, a, run, field, l1, l2):
    n = int(a.attrs["srt_samples"])
    data = run[field].values
    if field.startswith("sigma_") or field == "epot":
        data = data - data[0]
    time_ms = run["time"].values[:n] * 1e3
    ax.plot(time_ms, data[:n, l1], label=f"layer {l1}")
    ax.plot(time_ms, data[:n, l2], label=f"layer {l2}")
    ax.set_xlabel("time [ms]")
    ax.set_ylabel(label(field, units_of(run[field])))
    ax.legend()
    ax.set_title("a) receiver signals", fontsize=10)


def plot_srt(a, field, run, out, written):
    l1, l2 = int(a.attrs["srt_layer_1"]), int(a.attrs["srt_layer_2"])
    f = a["srt_frequency"].values / 1e3
    damped = bool(len(f)) and np.nanmax(np.abs(a["srt_inv_q"].values)) > 0.01
    rows = 3 if damped else 2
    fig, axes = plt.subplots(rows, 2, figsize=(10, 3.2 * rows))
    if run is not None:
        _srt_signals(axes[0, 0], a, run, field, l1, l2)
    else:
        axes[0, 0].set_axis_off()
    ax = axes[0, 1]
    ax.semilogy(f, a["srt_amplitude_1"].values ** 2, label=f"layer {l1}")
    ax.semilogy(f, a["srt_amplitude_2"].values ** 2, label=f"layer {l2}")
    ax.set_xlabel("frequency [kHz]")
    ax.set_ylabel("power |A(f)|$^2$")
    ax.legend()
    ax.set_title("b) power spectra (usable band)", fontsize=10)
    ax = axes[1, 0]
    ax.plot(f, a["srt_re_k"].values, ".-", ms=3)
    ax.set_xlabel("frequency [kHz]")
    ax.set_ylabel(label("Re k", units_of(a["srt_re_k"], "rad/m")))
    ax.set_title("c) real part of the wave number", fontsize=10)
    ax = axes[1, 1]
    ax.plot(f, a["srt_phase_velocity"].values, ".-", ms=3, label="phase velocity $v_p$")
    ax.plot(f, a["srt_group_velocity"].values, ".-", ms=3, label="group velocity $v_g$")
    v = _continuum_speed(a, field)
    ax.axhline(v, color="k", ls=":", label="continuum V = %.1f m/s" % v)
    ax.set_ylim(0, 1.3 * v)
    ax.set_xlabel("frequency [kHz]")
    ax.set_ylabel("velocity [m/s]")
    ax.legend(fontsize=8)
    ax.set_title("d) phase and group velocity", fontsize=10)
    if damped:
        ax = axes[2, 0]
        ax.plot(f, a["srt_im_k"].values, ".-", ms=3)
        ax.set_xlabel("frequency [kHz]")
        ax.set_ylabel(label("Im k", units_of(a["srt_im_k"], "rad/m")))
        ax.set_title("e) imaginary part of the wave number", fontsize=10)
        ax = axes[2, 1]
        ax.plot(f, a["srt_inv_q"].values, ".-", ms=3, label="2 Im k / Re k")
        ax.axhline(a.attrs["srt_inv_q_constant_q"], color="k", ls=":", label="constant-Q estimate")
        ax.set_xlabel("frequency [kHz]")
        ax.set_ylabel("1/Q")
        ax.legend(fontsize=8)
        ax.set_title("f) inverse quality factor", fontsize=10)
    fig.suptitle(f"spectral ratio technique, receivers at layers {l1} and {l2}", fontsize=11)
    save(fig, out, f"srt_{field}.png", written)


def plot_speed_distance(a, field, out, written):
    z = a["tof_distance"].values
    v = a["tof_local_speed"].values
    lam = a["tof_wavelength"].values
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    ax.plot(z, v, ".", ms=3, label="first peak, centre-weighted over 5 layers")
    ax.axhline(a.attrs["tof_speed_peak"], color="C1", ls="--",
               label="linear fit, layers %d..%d: %.1f m/s" % (a.attrs["tof_fit_first_layer"],
                                                               a.attrs["tof_fit_last_layer"],
                                                               a.attrs["tof_speed_peak"]))
    vt = _continuum_speed(a, field)
    ax.axhline(vt, color="k", label="continuum prediction %.1f m/s" % vt)
    ok = np.isfinite(v)
    if ok.any():
        lo, hi = np.nanpercentile(v[ok], [2, 95])  # the last layers of the window are cut short
        ax.set_ylim(min(lo, vt) * 0.97, max(hi, vt) * 1.02)
    ax.set_ylabel("speed [m/s]")
    ax.legend(fontsize=8)
    ax.set_title(f"speed of the first peak of {field} vs distance from the source", fontsize=10)
    bx.plot(z, lam, ".", ms=3)
    bx.set_xlabel("distance from the source z [m]")
    bx.set_ylabel("wavelength $\\lambda$ [m]")
    bx.set_title("wavelength from the local speed and the dispersion fit", fontsize=10)
    save(fig, out, f"speed_distance_{field}.png", written)


def plot_analysis(a, run, out, written):
    """Every figure of an analysis; `run` (the run's Dataset, may be None) gives panel a)."""
    field = a.attrs["field"]
    if "dispersion_amplitude" in a:
        plot_dispersion(a, field, out, written)
    if "frequency_space_power" in a:
        layer_z = run["layer_z"].values if run is not None else None
        plot_frequency_space(a, field, layer_z, out, written)
    if "srt_frequency" in a:
        plot_srt(a, field, run, out, written)
    if "tof_distance" in a:
        plot_speed_distance(a, field, out, written)
