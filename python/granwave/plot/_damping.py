"""granwave-plot --damping-study: first-peak amplitude against contact.gamma_n."""
import os

import numpy as np

from .. import open as open_file
from .. import open_analysis
from ._common import plt


def _row(path, layers):
    import tomllib

    run = open_file(path)
    analysis = open_analysis(path)
    if analysis is None:
        raise ValueError(f"{path} has no analysis: run `granwave analyze {path}` first")
    cfg = tomllib.loads(run.attrs["input"])
    lay = analysis["tof_layer"].values
    amp = np.abs(analysis["tof_peak_value"].values)
    amps = [amp[lay == layer][0] if (lay == layer).any() else np.nan for layer in layers]
    return float(cfg["contact"]["gamma_n"]), amps, cfg


def plot_damping_study(files, layers, out):
    """One figure over analysed run files that differ in contact.gamma_n; prints, per
    layer, where the amplitude falls fastest in ln gamma_n."""
    rows = [_row(path, layers) for path in files]
    cfg = rows[0][2]
    rows = sorted((g, a) for g, a, _ in rows)
    gammas = np.array([g for g, _ in rows])
    amps = np.array([a for _, a in rows])
    density = float(cfg["particles"]["density"])
    radius = float(cfg["packing"]["radius"])
    kn = float(cfg["contact"]["kn"])
    m_ij = density * 4 / 3 * np.pi * radius ** 3 / 2
    t_c = np.pi / np.sqrt(kn / m_ij)  # undamped linear contact duration
    fig, ax = plt.subplots(figsize=(8, 5))
    positive = gammas > 0
    for j, layer in enumerate(layers):
        ax.semilogx(gammas[positive], amps[positive, j], "o-", ms=4, label=f"layer {layer}")
        if (~positive).any():
            ax.axhline(amps[~positive][0, j], color=f"C{j}", ls=":", lw=0.8)
    ax.axvline(m_ij / (2 * t_c), color="k", ls="--", label="$t_\\gamma = m_{ij}/\\gamma_n = 2 t_c$")
    ax.set_xlabel("$\\gamma_n$ [kg/s]")
    ax.set_ylabel("first-peak amplitude [m/s]")
    ax.set_title("damping study: first-peak amplitude vs contact dissipation (dotted: $\\gamma_n$ = 0)",
                 fontsize=10)
    ax.legend(fontsize=8)
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "damping_study.png")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(f"granwave-plot: wrote {path}")
    lg = np.log(gammas[positive])
    for j, layer in enumerate(layers):
        slope = np.diff(amps[positive, j]) / np.diff(lg)
        if not np.isfinite(slope).any():
            continue
        i = int(np.nanargmin(slope))
        g_star = np.sqrt(gammas[positive][i] * gammas[positive][i + 1])
        print(f"granwave-plot: layer {layer}: steepest decay between gamma_n = {gammas[positive][i]:g} and "
              f"{gammas[positive][i + 1]:g} kg/s, t_gamma/t_c = {m_ij / g_star / t_c:.2f}")
    return 0
