"""Shared pieces of the figures: saving, labels with units, log images."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401 (re-exported to the figure modules)
import numpy as np  # noqa: E402


def save(fig, out, name, written):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    written.append(path)


def label(name, units):
    """'name [units]', or the name alone for a dimensionless quantity without units."""
    return f"{name} [{units}]" if units and units != "1" else name


def units_of(variable, default=""):
    return str(variable.attrs.get("units", default))


def field_units(name):
    """Units of a per-layer field from its name (as the run file's `units` attributes)."""
    for prefix, units in (("u_", "m"), ("v_", "m/s"), ("w_", "rad/s"), ("sigma_", "Pa"),
                          ("ekin", "J"), ("epot", "J")):
        if name.startswith(prefix):
            return units
    return ""


def log_image(values):
    """log10 of non-negative values, with zeros put 8 decades below the maximum."""
    values = np.nan_to_num(np.asarray(values, dtype=float))
    top = values.max() if values.size and values.max() > 0 else 1.0
    return np.log10(np.maximum(values, top * 1e-8))


def edges_extent(x):
    """imshow extent along an axis of equally spaced centres x."""
    step = x[1] - x[0] if len(x) > 1 else 1.0
    return x[0] - step / 2, x[-1] + step / 2


def parse_layers(text, count):
    """Comma-separated layer indices, the ones outside 0..count-1 dropped."""
    layers = [int(x) for x in text.split(",") if x.strip()]
    return [layer for layer in layers if 0 <= layer < count]
