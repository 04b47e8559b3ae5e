"""granwave: read the HDF5 files of the granwave solver as xarray Datasets.

    import granwave
    ds = granwave.open("results/fcc_p_wave.h5")     # a run: dims time, layer
    ds["v_z"].sel(layer=80).plot()                 # one layer's signal
    ds.swap_dims(layer="layer_z")                  # layers by position [m]

`open` reads every kind of granwave file (run, analysis, ensemble and its realizations,
modes and their realizations, lattice, eigen, packing, master equation): the root `kind`
attribute names it, or the layout does for files of older builds. See docs/python.md.
"""
import h5py

from . import _readers, _run
from ._common import default_analysis_path, find_analysis_group
from ._kinds import KINDS, kind_of

__all__ = ["open", "open_analysis", "kind_of", "KINDS", "default_analysis_path"]

_READERS = {
    "granwave_run": _run.run_dataset,
    "granwave_ensemble": _readers.ensemble_dataset,
    "granwave_realization": _readers.realization_dataset,
    "granwave_modes": _readers.modes_dataset,
    "granwave_mode_realization": lambda f: _readers.modes_dataset(f, realization=True),
    "granwave_lattice": _readers.lattice_dataset,
    "granwave_eigen": _readers.eigen_dataset,
    "granwave_packing": _readers.packing_dataset,
    "granwave_master_equation": _readers.master_equation_dataset,
}


def open(path, field=None):  # noqa: A001 (granwave.open, like xarray.open_dataset)
    """The granwave file at `path` as an xarray.Dataset (values loaded into memory, the
    file closed again). `field` picks the analysed field of an analysis file (default: the
    first). Raises ValueError for a file that is not a granwave file."""
    kind = kind_of(path)
    with h5py.File(path, "r") as f:
        if kind == "granwave_analysis":
            ds = _run.analysis_of_file(f, field)
            if ds is None:
                raise ValueError(f"{path}: an analysis file without analysis products")
        else:
            ds = _READERS[kind](f)
    ds.attrs["kind"] = kind
    ds.attrs["source_file"] = str(path)
    return ds


def open_analysis(path, analysis=None, field=None):
    """The analysis of a run: from `analysis` (an analysis file) if given, else from the
    run's default analysis file RUN.analysis.h5 if it exists, else from an /analysis group
    inside the run file (older builds). None when there is none."""
    import os

    candidates = [analysis] if analysis else [default_analysis_path(str(path)), path]
    for candidate in candidates:
        if candidate and os.path.exists(candidate):
            with h5py.File(candidate, "r") as f:
                if find_analysis_group(f, field) is not None:
                    ds = _run.analysis_of_file(f, field)
                    ds.attrs["source_file"] = str(candidate)
                    return ds
    if analysis:
        raise ValueError(f"{analysis}: no analysis products in this file")
    return None
