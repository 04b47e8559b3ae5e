#!/usr/bin/python3
"""Plots the speed table of scripts/lattice_speed_table.sh: CSV PNG."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

table = np.genfromtxt(sys.argv[1], delimiter=",", names=True)
ratio = table["ktkn"]
fig, ax = plt.subplots(figsize=(6, 4.2))
for wave, colour in (("P", "C0"), ("S", "C3")):
    ax.plot(ratio, table[wave + "_dem"], "o", color=colour, label=f"{wave}: DEM time of flight")
    ax.plot(ratio, table[wave + "_bloch"], "-", color=colour, label=f"{wave}: Bloch slope (free spins)")
    ax.plot(ratio, table[wave + "_tensor"], "--", color=colour, label=f"{wave}: stiffness tensor (affine)")
ax.set_xlabel("$k_t/k_n$")
ax.set_ylabel("wave speed [m/s]")
ax.set_title("FCC bar along z, a = 1 mm, $k_n$ = 1e5 N/m")
ax.legend(fontsize=8)
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
