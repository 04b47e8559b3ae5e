"""Which granwave file is this? The root `kind` attribute, or the structure of older files."""
import h5py

RUN = "granwave_run"
ANALYSIS = "granwave_analysis"
PACKING = "granwave_packing"
REALIZATION = "granwave_realization"
ENSEMBLE = "granwave_ensemble"
MODE_REALIZATION = "granwave_mode_realization"
MODES = "granwave_modes"
MASTER_EQUATION = "granwave_master_equation"
LATTICE = "granwave_lattice"
EIGEN = "granwave_eigen"

KINDS = (RUN, ANALYSIS, PACKING, REALIZATION, ENSEMBLE, MODE_REALIZATION, MODES,
         MASTER_EQUATION, LATTICE, EIGEN)

# Spellings of earlier builds.
_ALIASES = {"lattice": LATTICE}

# Files without a `kind` (older builds) are told apart by their top-level members, in this
# order: a run file that was analysed in place also has /analysis.
_BY_STRUCTURE = (
    ("signals", RUN),
    ("eigen", EIGEN),
    ("ensemble", ENSEMBLE),
    ("modes", MODES),
    ("lattice", LATTICE),
    ("master_equation", MASTER_EQUATION),
    ("analysis", ANALYSIS),
)


def text(value):
    """An HDF5 string attribute as str (h5py gives bytes for fixed-length strings)."""
    if isinstance(value, bytes):
        return value.decode()
    return str(value)


def kind_of_file(f):
    """The kind of an open h5py.File, or None when it is not a granwave file."""
    if "kind" in f.attrs:
        kind = text(f.attrs["kind"])
        kind = _ALIASES.get(kind, kind)
        return kind if kind in KINDS else None
    for member, kind in _BY_STRUCTURE:
        if member in f:
            return kind
    if "packing" in f and "state" in f["packing"]:
        return PACKING
    if "signal" in f and "spectrum" in f:
        return REALIZATION
    if "early_time" in f and "set_00" in f:
        return MODE_REALIZATION
    return None


def kind_of(path):
    """The kind of the granwave file at `path`; ValueError if it is not one."""
    try:
        with h5py.File(path, "r") as f:
            kind = kind_of_file(f)
    except OSError as error:
        raise ValueError(f"{path}: not an HDF5 file ({error})") from None
    if kind is None:
        raise ValueError(f"{path}: not a granwave file (no known `kind` attribute or layout)")
    return kind
