"""Figures of the files other than runs: ensembles, lattices, mode studies, packings,
master-equation solutions."""
import numpy as np

from ._common import edges_extent, field_units, label, log_image, parse_layers, plt, save, units_of
from ._run import default_layers


def plot_ensemble(ds, args, written):
    """Averaged signals at a few layers (with standard errors), the averaged frequency-space
    diagram and dispersion image; an ensemble file or one realization of it."""
    realization = "signal_mean" not in ds
    mean = ds["signal" if realization else "signal_mean"]
    field = ds.attrs.get("field", "signal")
    count = ds.sizes["layer"]
    layers = parse_layers(args.layers or default_layers(count), count)
    time_ms = ds["time"].values * 1e3
    units = units_of(mean) or field_units(field)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for layer in layers:
        z = float(ds["layer_z"][layer])
        line, = ax.plot(time_ms, mean.values[:, layer], label=f"layer {layer} (z = {z * 1e3:.3g} mm)")
        if not realization:
            err = ds["signal_stderr"].values[:, layer]
            ax.fill_between(time_ms, mean.values[:, layer] - err, mean.values[:, layer] + err,
                            color=line.get_color(), alpha=0.25, lw=0)
    ax.set_xlabel("time [ms]")
    ax.set_ylabel(label(field, units))
    ax.legend()
    what = "one realization" if realization else f"mean of {ds.attrs.get('realizations', '?')} realizations (band: standard error)"
    ax.set_title(f"{field}, {what}", fontsize=10)
    save(fig, args.out, f"ensemble_signals_{field}.png", written)

    spectrum = ds["spectrum" if realization else "spectrum_mean"].values
    f_khz = ds["frequency"].values / 1e3
    z_lo, z_hi = edges_extent(ds["layer_z"].values)
    fig, ax = plt.subplots(figsize=(8, 5))
    im = ax.imshow(log_image(spectrum), aspect="auto", origin="lower", cmap="gray_r",
                   extent=[z_lo, z_hi, 0, f_khz[-1]])
    fig.colorbar(im, ax=ax, label=f"log10 |A(f)| [log10({units} s)]")
    ax.set_xlabel("layer position z [m]")
    ax.set_ylabel("frequency f [kHz]")
    ax.set_title(f"frequency-space diagram of {field}", fontsize=10)
    save(fig, args.out, f"ensemble_frequency_space_{field}.png", written)

    image = ds["dispersion" if realization else "dispersion_mean"].values
    k = ds["wavenumber"].values
    k_lo, k_hi = edges_extent(k)
    fig, ax = plt.subplots(figsize=(8, 5))
    im = ax.imshow(log_image(image), aspect="auto", origin="lower", cmap="gray_r",
                   extent=[k_lo, k_hi, 0, f_khz[-1]])
    fig.colorbar(im, ax=ax, label=f"log10 |F(f, k)| [log10({units} s m)]")
    ax.set_xlabel("wave number k [rad/m]")
    ax.set_ylabel("frequency f [kHz]")
    ax.set_title(f"dispersion image of {field}", fontsize=10)
    save(fig, args.out, f"ensemble_dispersion_{field}.png", written)


def plot_lattice(ds, args, written):
    fig, ax = plt.subplots(figsize=(8, 5))
    k = ds["k"].values
    for b in range(ds.sizes["branch"]):
        ax.plot(k, ds["frequency"].values[:, b] / 1e3, label=str(ds["label"].values[b]))
    ax.set_xlabel("wave number k [rad/m]")
    ax.set_ylabel("frequency f [kHz]")
    direction = ds.attrs.get("direction")
    ax.set_title(f"Bloch branches of the FCC lattice, k along {np.round(direction, 3) if direction is not None else '?'}",
                 fontsize=10)
    ax.legend(fontsize=8)
    save(fig, args.out, "lattice_branches.png", written)


def _modes_field(ds, args):
    fields = [x for x in str(ds.attrs.get("fields", "")).split(",") if x]
    field = args.field or (fields[0] if fields else None)
    if field not in fields:
        raise ValueError(f"no mode field '{field}' in this file (has: {', '.join(fields)})")
    return field


def plot_modes(ds, args, written):
    """Per mode set: the wavelength-time image A(kappa, t) and the frequency-mode image."""
    field = _modes_field(ds, args)
    mean = f"{field}_amplitude" if f"{field}_amplitude" in ds else f"{field}_amplitude_mean"
    image = f"{field}_image" if f"{field}_image" in ds else f"{field}_image_mean"
    bands = ds["band"].values
    time_ms = ds["time"].values * 1e3
    f_khz = ds["frequency"].values / 1e3
    for s in range(ds.sizes["set"]):
        tag = str(ds["set_label"].values[s])
        fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.5))
        im = ax.imshow(log_image(ds[mean].values[s].T), aspect="auto", origin="lower", cmap="viridis",
                       extent=[time_ms[0], time_ms[-1], bands[0] - 0.5, bands[-1] + 0.5])
        fig.colorbar(im, ax=ax, label=f"log10 A($\\kappa$, t) [log10({units_of(ds[mean]) or field_units(field)})]")
        ax.set_xlabel("time [ms]")
        ax.set_ylabel("mode number $\\kappa$")
        ax.set_title(f"set {tag}: mode amplitudes of {field}", fontsize=10)
        im = bx.imshow(log_image(ds[image].values[s].T), aspect="auto", origin="lower", cmap="viridis",
                       extent=[f_khz[0], f_khz[-1], bands[0] - 0.5, bands[-1] + 0.5])
        fig.colorbar(im, ax=bx, label=f"log10 frequency-mode image [log10({field_units(field)} s)]")
        if "lattice_frequency" in ds:
            bx.plot(ds["lattice_frequency"].values / 1e3, bands, "w--", lw=0.8, label="lattice P branch")
            bx.legend(fontsize=8)
        bx.set_xlabel("frequency f [kHz]")
        bx.set_ylabel("mode number $\\kappa$")
        bx.set_title(f"set {tag}: frequency-mode image", fontsize=10)
        save(fig, args.out, f"modes_set_{s:02d}_{field}.png", written)


def plot_packing(ds, args, written):
    """Radius histogram and the layer profile (particles per layer, mean radius)."""
    radius = ds["radius"].values
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2))
    ax.hist(radius * 1e3, bins=min(50, max(5, radius.size // 10)), color="tab:blue")
    ax.set_xlabel("radius [mm]")
    ax.set_ylabel("particles")
    ax.set_title(f"radius distribution of {radius.size} particles", fontsize=10)
    layer = ds["particle_layer"].values
    z = ds["layer_z"].values if "layer_z" in ds else np.arange(layer.max() + 1)
    counts = np.bincount(layer, minlength=z.size)
    sums = np.bincount(layer, weights=radius, minlength=z.size)
    bx.plot(z, counts, "o-", ms=3, label="particles per layer")
    bx.set_xlabel("layer position z [m]")
    bx.set_ylabel("particles per layer")
    cx = bx.twinx()
    cx.plot(z, np.where(counts > 0, sums / np.maximum(counts, 1), np.nan) * 1e3, "s-", ms=3, color="C1")
    cx.set_ylabel("mean radius [mm]", color="C1")
    bx.set_title("layer profile", fontsize=10)
    save(fig, args.out, "packing.png", written)


def plot_master_equation(ds, args, written):
    fig, ax = plt.subplots(figsize=(8, 4.5))
    q = ds["q"].values
    time_ms = ds["time"].values * 1e3
    modes = np.atleast_1d(ds.attrs.get("modes", []))
    shown = [int(m) for m in modes] or list(np.argsort(q[-1])[-5:] + 1)
    for m in shown:
        ax.plot(time_ms, q[:, m - 1], label=f"$\\kappa$ = {m}")
    ax.plot(time_ms, 1 - q[:, [m - 1 for m in shown]].sum(axis=1), "k--", label="all other bands")
    ax.set_xlabel("time [ms]")
    ax.set_ylabel("energy fraction q")
    ax.legend(fontsize=8)
    ax.set_title(f"master equation, c_hat = {ds.attrs.get('c_hat', float('nan')):.4g} 1/s$^2$", fontsize=10)
    save(fig, args.out, "master_equation.png", written)
