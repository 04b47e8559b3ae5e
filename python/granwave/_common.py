"""Small helpers shared by the readers: attributes, units, the analysis-file lookup."""
import os

import numpy as np

from ._kinds import text


def attrs_of(obj, prefix=""):
    """An HDF5 object's attributes as plain Python/numpy values (strings decoded)."""
    out = {}
    for key, value in obj.attrs.items():
        if isinstance(value, (bytes, str)):
            value = text(value)
        elif isinstance(value, np.ndarray) and value.dtype.kind in "SO":
            value = " ".join(text(v) for v in value.ravel())
        elif isinstance(value, np.generic):
            value = value.item()
        out[prefix + key] = value
    return out


def with_units(attrs, units):
    """`attrs` with a `units` entry (kept when the file already names them)."""
    out = dict(attrs)
    if units is not None and "units" not in out:
        out["units"] = units
    return out


def dataset_attrs(dataset, units=None):
    """A dataset's own attributes minus HDF5's dimension-scale bookkeeping."""
    skip = ("CLASS", "NAME", "DIMENSION_LIST", "REFERENCE_LIST", "coordinates", "_Netcdf4Dimid")
    attrs = {k: v for k, v in attrs_of(dataset).items() if k not in skip}
    return with_units(attrs, units)


def default_analysis_path(run_path):
    """Where `granwave analyze RUN.h5` writes by default: RUN.analysis.h5 beside the run."""
    root, ext = os.path.splitext(run_path)
    return (root if ext == ".h5" else run_path) + ".analysis.h5"


def find_analysis_group(f, field=None):
    """The analysis group of an open file: the old in-file layout (/analysis/tof ...) or
    the analysis file's /analysis/<field>/<tag> (the `latest` link when there is one).
    None when the file holds no analysis."""
    if "analysis" not in f:
        return None
    a = f["analysis"]
    if "tof" in a or "dispersion" in a:
        return a
    fields = sorted(a.keys())
    if not fields:
        return None
    if field is None:
        field = fields[0]
    if field not in a:
        raise ValueError(f"{f.filename}: no analysis of field '{field}' (has: {', '.join(fields)})")
    g = a[field]
    if "latest" in g:
        return g["latest"]
    tags = sorted(g.keys())
    return g[tags[-1]] if tags else None
