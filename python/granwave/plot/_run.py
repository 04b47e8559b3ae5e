"""Figures of a run file: signals, space-time image, energy."""
import numpy as np

from ._common import label, parse_layers, plt, save, units_of


def pick_field(ds):
    """The field that shows the excited wave best: v_z for P, v_x for S, w_z for R."""
    try:
        import tomllib

        cfg = tomllib.loads(ds.attrs.get("input", ""))
    except Exception:  # no tomllib (Python < 3.11) or no input: the default
        return "v_z"
    source = cfg.get("source", {})
    if source.get("type", "velocity_pulse") != "velocity_pulse":
        return "v_z"
    velocity = np.abs(np.array(source.get("velocity", [0, 0, 0.01]), dtype=float))
    return "v_" + "xyz"[int(np.argmax(velocity))] if velocity.max() > 0 else "w_z"


def default_layers(count):
    """Three layers spread over the bar: 10, 80, 150 of 200, scaled to the bar's length."""
    return ",".join(str(int(round(count * share))) for share in (0.05, 0.4, 0.75))


def plot_signals(ds, field, layers, out, written):
    time_ms = ds["time"].values * 1e3
    data = ds[field]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for layer in layers:
        z = float(ds["layer_z"][layer])
        ax.plot(time_ms, data.values[:, layer], label=f"layer {layer} (z = {z * 1e3:.3g} mm)")
    ax.set_xlabel("time [ms]")
    ax.set_ylabel(label(field, units_of(data)))
    ax.legend()
    ax.set_title(f"{field} at selected layers")
    save(fig, out, f"signals_{field}.png", written)


def plot_spacetime(ds, field, out, written):
    time_ms = ds["time"].values * 1e3
    z = ds["layer_z"].values
    data = ds[field].values
    fig, ax = plt.subplots(figsize=(8, 4.5))
    limit = np.nanmax(np.abs(data)) if data.size else 1.0
    limit = limit if limit > 0 else 1.0
    dz = z[1] - z[0] if z.size > 1 else 1.0
    im = ax.imshow(data.T, aspect="auto", origin="lower", cmap="RdBu_r", vmin=-limit, vmax=limit,
                   extent=[time_ms[0], time_ms[-1], z[0] - dz / 2, z[-1] + dz / 2])
    fig.colorbar(im, ax=ax, label=label(field, units_of(ds[field])))
    ax.set_xlabel("time [ms]")
    ax.set_ylabel("layer position z [m]")
    ax.set_title(f"{field} over time and layer")
    save(fig, out, f"spacetime_{field}.png", written)


def plot_energy(ds, out, written):
    if "global_ekin" not in ds or "global_epot" not in ds:
        return
    time_ms = ds["time"].values * 1e3
    ekin, epot = ds["global_ekin"].values, ds["global_epot"].values
    elastic = epot - epot[0] if epot.size else epot
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(time_ms, ekin, label="kinetic")
    ax.plot(time_ms, elastic, label="elastic - elastic(t=0)")
    ax.plot(time_ms, ekin + elastic, label="wave energy")
    ax.set_xlabel("time [ms]")
    ax.set_ylabel("energy [J]")
    ax.legend()
    save(fig, out, "energy.png", written)


def plot_run(ds, args, written):
    field = args.field or pick_field(ds)
    if field not in ds or ds[field].dims != ("time", "layer"):
        fields = [k for k, v in ds.data_vars.items() if v.dims == ("time", "layer")]
        raise ValueError(f"no per-layer field '{field}' in this run file (has: {', '.join(fields)})")
    count = ds.sizes["layer"]
    layers = parse_layers(args.layers or default_layers(count), count)
    plot_signals(ds, field, layers, args.out, written)
    plot_spacetime(ds, field, args.out, written)
    plot_energy(ds, args.out, written)
    return field
