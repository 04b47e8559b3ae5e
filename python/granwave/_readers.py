"""The other granwave file kinds as xarray Datasets: ensembles, mode studies, lattices,
eigen solves, packings and master-equation solutions."""
import numpy as np
import xarray as xr

from ._common import attrs_of, dataset_attrs
from ._kinds import text


def _table(group, dim):
    """One variable per column of a table group (e.g. /ensemble/realizations)."""
    return {name: (dim, d[:], dataset_attrs(d)) for name, d in group.items()}


def _layer_coords(layer_z):
    return {
        "layer": ("layer", np.arange(layer_z.size, dtype=np.int32),
                  {"units": "1", "long_name": "layer index"}),
        "layer_z": ("layer", layer_z, {"units": "m"}),
    }


def _centred_wavenumber(layers, spacing):
    """k_q = 2 pi (q - L/2) / (L dz), the column order of the dispersion images."""
    return 2 * np.pi * (np.arange(layers) - layers // 2) / (layers * spacing)


def ensemble_dataset(f):
    e = f["ensemble"]
    coords = {
        "time": ("time", e["time"][:], dataset_attrs(e["time"], "s")),
        "frequency": ("frequency", e["frequency"][:], dataset_attrs(e["frequency"], "Hz")),
        "wavenumber": ("wavenumber", e["wavenumber"][:], dataset_attrs(e["wavenumber"], "rad/m")),
        **_layer_coords(e["layer_z"][:]),
    }
    field = text(f.attrs.get("field", "signal"))
    dims = {"signal": ("time", "layer"), "spectrum": ("frequency", "layer"),
            "dispersion": ("frequency", "wavenumber"), "clapping": ("time",)}
    data = {}
    for base, d in dims.items():
        for stat in ("mean", "stderr"):
            name = f"{base}_{stat}"
            if name in e:
                data[name] = (d, e[name][:], dataset_attrs(e[name], "1" if base == "clapping" else None))
    if "realizations" in e:
        data.update({"realization_" + k: v for k, v in _table(e["realizations"], "realization").items()})
    attrs = attrs_of(f)
    attrs["field"] = field
    return xr.Dataset(data, coords=coords, attrs=attrs)


def realization_dataset(f):
    """One realization of an ensemble (FILE.h5.parts/realization_NNNNN.h5)."""
    time = f["time"][:]
    layer_z = f["layer_z"][:]
    spacing = float(f.attrs["layer_spacing"])
    interval = float(f.attrs["interval"])
    n_freq = f["spectrum"].shape[0]
    coords = {
        "time": ("time", time, {"units": "s"}),
        "frequency": ("frequency", np.arange(n_freq) / (time.size * interval), {"units": "Hz"}),
        "wavenumber": ("wavenumber", _centred_wavenumber(layer_z.size, spacing), {"units": "rad/m"}),
        **_layer_coords(layer_z),
    }
    data = {
        "signal": (("time", "layer"), f["signal"][:], dataset_attrs(f["signal"])),
        "clapping": ("time", f["clapping"][:], dataset_attrs(f["clapping"], "1")),
        "spectrum": (("frequency", "layer"), f["spectrum"][:], dataset_attrs(f["spectrum"])),
        "dispersion": (("frequency", "wavenumber"), f["dispersion"][:], dataset_attrs(f["dispersion"])),
    }
    attrs = attrs_of(f)
    if "relax" in f:
        attrs.update(attrs_of(f["relax"], "relax_"))
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _set_groups(parent):
    return [parent[k] for k in sorted(parent.keys()) if k.startswith("set_")]


def _stack(groups, path, shape):
    """One array [set, ...] from the same dataset in every set group (NaN where absent)."""
    out = np.full((len(groups),) + shape, np.nan)
    for i, g in enumerate(groups):
        if path in g:
            out[i] = g[path][:]
    return out


# The per-field spectra of a mode set and their time-like axis.
_MODE_SPECTRA = {
    "early_amplitude_mean": "early_time", "early_amplitude_stderr": "early_time", "early_scaled": "early_time",
    "amplitude_mean": "time", "amplitude_stderr": "time", "scaled": "time",
    "image_mean": "frequency", "image_stderr": "frequency",
}
_REALIZATION_SPECTRA = {"early_amplitude": "early_time", "amplitude": "time", "image": "frequency"}


def _mode_sets(groups, fields, sizes, data, realization):
    """Per field, the [set, time|early_time|frequency, band] spectra of every mode set."""
    spectra = _REALIZATION_SPECTRA if realization else _MODE_SPECTRA
    for field in fields:
        for base, axis in spectra.items():
            path = f"{field}/{base}"
            if any(path in g for g in groups):
                data[f"{field}_{base}"] = (("set", axis, "band"),
                                           _stack(groups, path, (sizes[axis], sizes["band"])), {})


def modes_dataset(f, realization=False):
    m = f if realization else f["modes"]
    attrs = attrs_of(f)
    attrs.update(attrs_of(m) if not realization else {})
    fields = [x for x in text(attrs.get("fields", m.attrs.get("fields", ""))).split(",") if x]
    groups = _set_groups(m)
    bands = int(attrs.get("bands", m.attrs.get("bands", 0)))
    time = m["time"][:]
    interval = float(attrs.get("interval", m.attrs.get("interval", 0.0)))
    if "frequency" in m:
        frequency = m["frequency"][:]
    else:
        frequency = np.arange(time.size // 2 + 1) / (time.size * interval)
    mode_number = m["mode_number"][:] if "mode_number" in m else np.arange(1, bands + 1)
    coords = {
        "time": ("time", time, {"units": "s"}),
        "early_time": ("early_time", m["early_time"][:], {"units": "s"}),
        "frequency": ("frequency", frequency, {"units": "Hz"}),
        "band": ("band", mode_number.astype(np.int64), {"units": "1", "long_name": "mode number kappa"}),
        "set": ("set", np.arange(len(groups)), {"units": "1"}),
        "set_label": ("set", [text(g.attrs.get("label", "+".join(str(int(x)) for x in g["inserted"][:])))
                              for g in groups], {}),
    }
    if "wavelength" in m:
        coords["wavelength"] = ("band", m["wavelength"][:], {"units": "1", "long_name": "wavelength in layers"})
    sizes = {"time": time.size, "early_time": coords["early_time"][1].size,
             "frequency": frequency.size, "band": mode_number.size}
    data = {}
    _mode_sets(groups, fields, sizes, data, realization)
    clap = "clapping" if realization else "clapping_mean"
    data["clapping" if realization else "clapping_mean"] = (("set", "time"), _stack(groups, clap, (time.size,)), {"units": "1"})
    if not realization:
        data["clapping_stderr"] = (("set", "time"), _stack(groups, "clapping_stderr", (time.size,)), {"units": "1"})
        if "lattice_frequency" in m:
            data["lattice_frequency"] = ("band", m["lattice_frequency"][:], {"units": "Hz"})
        for name in ("decay", "decay_stderr", "decay_unscaled", "decay_unscaled_stderr", "c_i", "c_i_stderr"):
            values = [float(g["rates"].attrs[name]) if "rates" in g and name in g["rates"].attrs else np.nan
                      for g in groups]
            data["rate_" + name] = ("set", np.array(values), {"units": "1/s^2"})
        for field in fields:
            path = f"superposition/{field}/image"
            if path in m:
                data[f"{field}_superposition_image"] = (("frequency", "band"), m[path][:], {})
        if "realizations" in m:
            data.update({"realization_" + k: v for k, v in _table(m["realizations"], "realization").items()})
        if "linear_growth" in m:
            attrs.update(attrs_of(m["linear_growth"], "linear_growth_"))
    return xr.Dataset(data, coords=coords, attrs=attrs)


def lattice_dataset(f):
    g = f["lattice"]
    labels = text(g.attrs.get("labels", "")).split()
    branches = g["frequency"].shape[1]
    coords = {
        "k": ("k", g["k"][:], {"units": "rad/m", "long_name": "wave number along direction"}),
        "branch": ("branch", np.arange(branches), {"units": "1"}),
        "label": ("branch", labels if len(labels) == branches else [str(b) for b in range(branches)], {}),
        "component": ("component", ["u_x", "u_y", "u_z", "phi_x", "phi_y", "phi_z"], {}),
    }
    data = {
        "frequency": (("k", "branch"), g["frequency"][:], {"units": "Hz"}),
        "content": (("k", "branch", "component"), g["content"][:], {"units": "1"}),
    }
    attrs = attrs_of(f)
    attrs["kind"] = "granwave_lattice"
    attrs.update(attrs_of(g))
    units = {"zone_edge": "rad/m", "contact_distance": "m", "kn": "N/m", "kt": "N/m", "mass": "kg",
             "inertia": "kg m^2", "lever": "m", "preload": "N", "slope_P": "m/s", "slope_S": "m/s"}
    for name, unit in units.items():
        if name in attrs:
            attrs.setdefault(name + "_units", unit)
    return xr.Dataset(data, coords=coords, attrs=attrs)


def eigen_dataset(f):
    e = f["eigen"]
    coords, data = {}, {}
    if "frequency" in e:
        coords["mode"] = ("mode", np.arange(e["frequency"].shape[0]), {"units": "1"})
        data["frequency"] = ("mode", e["frequency"][:], dataset_attrs(e["frequency"], "Hz"))
    if "eigenvalue" in e and e["eigenvalue"].shape[0] == e["frequency"].shape[0]:
        data["eigenvalue"] = ("mode", e["eigenvalue"][:], dataset_attrs(e["eigenvalue"], "rad^2/s^2"))
    if "dof_particle_id" in e:
        data["dof_particle_id"] = ("dof_block", e["dof_particle_id"][:], {})
    if "eigenvectors" in e:
        data["eigenvectors"] = (("mode", "dof"), e["eigenvectors"][:], {})
    if "dos" in e:
        d = e["dos"]
        edges = d["edges"][:]
        coords["dos_frequency"] = ("dos_bin", 0.5 * (edges[1:] + edges[:-1]), {"units": "Hz", "long_name": "bin centre"})
        data["dos_edges"] = ("dos_edge", edges, {"units": "Hz"})
        data["dos_counts"] = ("dos_bin", d["counts"][:], {"units": "1", "long_name": "modes per bin"})
        for name in ("check_frequency", "check_exact_count", "check_estimated_count"):
            if name in d:
                data["dos_" + name] = ("dos_check", d[name][:], {"units": "Hz" if name == "check_frequency" else "1"})
        if "kpm_moments" in d:
            data["dos_kpm_moments"] = ("kpm_moment", d["kpm_moments"][:], {"units": "1"})
    if "dispersion" in e:
        d = e["dispersion"]
        edges = d["frequency_edges"][:]
        coords["wavenumber_index"] = ("wavenumber_index", d["wavenumber_index"][:], {"units": "1"})
        coords["dispersion_frequency"] = ("dispersion_bin", 0.5 * (edges[1:] + edges[:-1]), {"units": "Hz"})
        for name in ("longitudinal", "transverse"):
            if name in d:
                data["dispersion_" + name] = (("mode", "wavenumber_index"), d[name][:], {})
            if "image_" + name in d:
                data["dispersion_image_" + name] = (("dispersion_bin", "wavenumber_index"), d["image_" + name][:], {})
    attrs = attrs_of(f)
    attrs["kind"] = "granwave_eigen"
    attrs.update(attrs_of(e))
    for name, unit in (("eigenvalue_bound", "rad^2/s^2"), ("wall_seconds", "s")):
        if name in attrs:
            attrs.setdefault(name + "_units", unit)
    return xr.Dataset(data, coords=coords, attrs=attrs)


def packing_dataset(f):
    p = f["packing"]
    s = p["state"]
    n = s["id"].shape[0]
    units = {"radius": "m", "mass": "kg", "inertia": "kg m^2", "inv_mass": "1/kg", "inv_inertia": "1/(kg m^2)",
             "position": "m", "position0": "m", "velocity": "m/s", "angular_velocity": "rad/s",
             "force": "N", "torque": "N m", "rotation": "rad", "shift": "m"}
    data = {}
    for name, d in s.items():
        first = "particle" if d.shape[0] == n and name not in ("owner_id", "partner_id", "touching", "shift",
                                                                  "history") else "contact_entry"
        dims = (first,) + (("xyz",) if d.ndim == 2 and d.shape[1] == 3 and name != "history" else
                           tuple(f"{name}_{i}" for i in range(1, d.ndim)))
        # `layer` names the layer axis (layer_z) here as in every other kind.
        data["particle_layer" if name == "layer" else name] = (dims, d[:], dataset_attrs(d, units.get(name)))
    coords = {"xyz": ("xyz", ["x", "y", "z"], {})}
    if "layer_z" in p:
        coords.update(_layer_coords(p["layer_z"][:]))
    attrs = attrs_of(f)
    attrs.update(attrs_of(p, "packing_"))
    for name in ("layer_spacing", "box_lo", "box_hi"):
        attrs.setdefault(f"packing_{name}_units", "m")
    if "relax" in f:
        attrs.update(attrs_of(f["relax"], "relax_"))
    return xr.Dataset(data, coords=coords, attrs=attrs)


def master_equation_dataset(f):
    g = f["master_equation"]
    bands = g["q"].shape[1]
    coords = {
        "time": ("time", g["time"][:], {"units": "s"}),
        "band": ("band", np.arange(1, bands + 1), {"units": "1", "long_name": "mode number kappa"}),
    }
    data = {
        "tau": ("time", g["tau"][:], {"units": "s^2", "long_name": "t^2"}),
        "q": (("time", "band"), g["q"][:], {"units": "1", "long_name": "energy fraction"}),
    }
    attrs = attrs_of(f)
    attrs.update(attrs_of(g))
    attrs.setdefault("c_hat_units", "1/s^2")
    return xr.Dataset(data, coords=coords, attrs=attrs)
