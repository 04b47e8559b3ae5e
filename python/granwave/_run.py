"""Run files (`granwave run`) and analysis products as xarray Datasets."""
import numpy as np
import xarray as xr

from ._common import attrs_of, dataset_attrs, find_analysis_group
from ._kinds import text

# Units of numeric attributes of files written before attributes carried `<name>_units`.
PACKING_ATTRIBUTE_UNITS = {"layer_spacing": "m", "box_lo": "m", "box_hi": "m"}


def _field_names(group, attribute):
    if attribute in group.attrs:
        return [n for n in text(group.attrs[attribute]).split(",") if n]
    skip = ("time", "layer_z", "layer")
    return [k for k, v in group.items() if k not in skip and hasattr(v, "shape")]


def _series_length(signals, layer_fields, global_fields):
    # A crash in the middle of an append can leave series of different lengths.
    lengths = [signals["time"].shape[0]] + [signals[k].shape[0] for k in layer_fields]
    if "global" in signals:
        lengths += [signals["global"][k].shape[0] for k in global_fields]
    return min(lengths)


def run_dataset(f):
    """Dataset of /signals: dims (time, layer); coords time [s], layer, layer_z [m];
    per-layer fields under their names, global series as `global_<name>` on time."""
    s = f["signals"]
    layer_fields = _field_names(s, "layer_fields")
    global_fields = _field_names(s["global"], "global_fields") if "global" in s else []
    n = _series_length(s, layer_fields, global_fields)
    layer_z = s["layer_z"][:]
    coords = {
        "time": ("time", s["time"][:n], dataset_attrs(s["time"], "s")),
        "layer": ("layer", np.arange(layer_z.size, dtype=np.int32),
                  {"units": "1", "long_name": "layer index"}),
        "layer_z": ("layer", layer_z, dataset_attrs(s["layer_z"], "m")),
    }
    data = {}
    for name in layer_fields:
        d = s[name]
        dims = ("time", "layer") if d.ndim == 2 else ("time",)
        data[name] = (dims, d[:n], dataset_attrs(d))
    for name in global_fields:
        d = s["global"][name]
        data["global_" + name] = ("time", d[:n], dataset_attrs(d))
    attrs = attrs_of(f)
    attrs["kind"] = "granwave_run"
    if "packing" in f:
        attrs.update(attrs_of(f["packing"], "packing_"))
        for name, units in PACKING_ATTRIBUTE_UNITS.items():
            attrs.setdefault(f"packing_{name}_units", units)
    if "perf" in f:
        attrs.update(attrs_of(f["perf"], "perf_"))
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _vars(group, dim, names, out, prefix, units=None):
    for name in names:
        if name in group:
            d = group[name]
            out[prefix + name] = (dim if d.ndim == 1 else d.ndim * (dim,), d[:],
                                  dataset_attrs(d, (units or {}).get(name)))


def analysis_dataset(group, attrs=None):
    """The products of `granwave analyze` (one field, one setting) as a Dataset. Each
    product has its own axes: tof_layer; dispersion_frequency x angular_wavenumber;
    spectrum_frequency x layer; srt_frequency."""
    data, coords = {}, {}
    out_attrs = dict(attrs or {})
    out_attrs.update(attrs_of(group))
    out_attrs.setdefault("kind", "granwave_analysis")
    if "tof" in group:
        t = group["tof"]
        coords["tof_layer"] = ("tof_layer", t["layer"][:], {"units": "1", "long_name": "layer index"})
        names = [k for k in t.keys() if k != "layer"]
        _vars(t, "tof_layer", names, data, "tof_")
        out_attrs.update(attrs_of(t, "tof_"))
    if "dispersion" in group:
        d = group["dispersion"]
        coords["dispersion_frequency"] = ("dispersion_frequency", d["frequency"][:],
                                          dataset_attrs(d["frequency"], "Hz"))
        coords["angular_wavenumber"] = ("angular_wavenumber", d["angular_wavenumber"][:],
                                        dataset_attrs(d["angular_wavenumber"], "rad/m"))
        coords["wavenumber"] = ("angular_wavenumber", d["wavenumber"][:],
                                dataset_attrs(d["wavenumber"], "1/m"))
        data["dispersion_amplitude"] = (("dispersion_frequency", "angular_wavenumber"),
                                        d["amplitude"][:], dataset_attrs(d["amplitude"]))
        data["dispersion_ridge_omega"] = ("angular_wavenumber", d["ridge_omega"][:],
                                          dataset_attrs(d["ridge_omega"], "rad/s"))
        if "mean_frequency" in d:
            coords["mean_frequency"] = ("positive_frequency", d["mean_frequency"][:],
                                        dataset_attrs(d["mean_frequency"], "Hz"))
            data["dispersion_mean_wavenumber"] = ("positive_frequency", d["mean_wavenumber"][:],
                                                  dataset_attrs(d["mean_wavenumber"], "1/m"))
        if "band_gaps" in d:
            data["dispersion_band_gaps"] = (("band_gap", "edge"), d["band_gaps"][:],
                                            dataset_attrs(d["band_gaps"], "Hz"))
        out_attrs.update(attrs_of(d, "dispersion_"))
    if "frequency_space" in group:
        fs = group["frequency_space"]
        coords["spectrum_frequency"] = ("spectrum_frequency", fs["frequency"][:],
                                        dataset_attrs(fs["frequency"], "Hz"))
        data["frequency_space_power"] = (("spectrum_frequency", "layer"), fs["power"][:],
                                         dataset_attrs(fs["power"]))
        coords["layer"] = ("layer", np.arange(fs["power"].shape[1], dtype=np.int32),
                           {"units": "1", "long_name": "layer index"})
    if "srt" in group:
        s = group["srt"]
        coords["srt_frequency"] = ("srt_frequency", s["frequency"][:],
                                   dataset_attrs(s["frequency"], "Hz"))
        units = {"re_k": "rad/m", "im_k": "rad/m", "phase_velocity": "m/s",
                 "group_velocity": "m/s", "inv_q": "1"}
        _vars(s, "srt_frequency", [k for k in s.keys() if k != "frequency"], data, "srt_", units)
        out_attrs.update(attrs_of(s, "srt_"))
    if "stiffness" in group:
        c = group["stiffness"]
        if "C" in c:
            data["stiffness_C"] = (("i", "j", "k", "l"), c["C"][:], dataset_attrs(c["C"], "Pa"))
        out_attrs.update(attrs_of(c, "stiffness_"))
    return xr.Dataset(data, coords=coords, attrs=out_attrs)


def analysis_of_file(f, field=None):
    group = find_analysis_group(f, field)
    if group is None:
        return None
    ds = analysis_dataset(group, {"source_file": f.filename})
    parts = group.name.split("/")  # /analysis/<field>/<tag> in an analysis file
    if "field" not in ds.attrs and len(parts) >= 4:
        ds.attrs["field"] = parts[2]
    return ds
