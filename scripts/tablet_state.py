#!/usr/bin/python3
"""One line per tablet state (thesis 4.2): the walls' distances, the volume fraction nu and
the coordination number C (particle contacts, and with the walls' contacts) of a granwave
packing file, lengths in the reduced unit of
thesis Table 4.1 (mm) or SI with --si.

  scripts/tablet_state.py PACKING.h5 [...] [--si] [--json]

Reads /packing/state (radius, the walls' saved state and the contact list) only.
"""
import argparse
import json
import math
import sys

import h5py
import numpy as np

LENGTH, MASS, TIME = 1e-3, 1e-6, 1e-4  # SI size of the reduced units
STRESS = MASS / (LENGTH * TIME * TIME)


def state_of(path):
    with h5py.File(path, "r") as f:
        s = f["packing/state"]
        radius = s["radius"][:]
        names = s.attrs["wall_names"]
        names = names.decode() if isinstance(names, bytes) else str(names)
        walls = dict(zip(names.split(","), np.asarray(s.attrs["wall_state"]).reshape(-1)[:-1].reshape(-1, 3)))
        touching = s["touching"][:]
        position = s["position"][:]
    extent = []
    for axis in "xyz":
        lower, upper = walls.get(axis + "_lower"), walls.get(axis + "_upper")
        if lower is None or upper is None:
            raise SystemExit(f"{path}: no pair of {axis} walls: not a tablet state")
        extent.append(upper[0] - lower[0])
    volume = extent[0] * extent[1] * extent[2]
    solid = float(np.sum(4.0 / 3.0 * math.pi * radius**3))
    # Each contact is listed from both of its particles.
    contacts = int(np.count_nonzero(touching)) / 2
    # A particle touches a planar wall where the wall is nearer than its radius.
    wall_contacts = 0
    for name, state in walls.items():
        axis = "xyz".index(name[0])
        wall_contacts += int(np.count_nonzero(np.abs(position[:, axis] - state[0]) < radius))
    return {
        "file": path,
        "particles": int(radius.size),
        "extent": extent,
        "volume_fraction": solid / volume,
        "coordination_number": 2.0 * contacts / radius.size,
        # Contacts per particle with the walls' contacts counted: the thesis's C, as far as
        # its numbers tell (docs/validation.md, "Tablets").
        "wall_contacts": wall_contacts,
        "coordination_with_walls": (2.0 * contacts + wall_contacts) / radius.size,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("files", nargs="+")
    parser.add_argument("--si", action="store_true", help="lengths in m instead of mm")
    parser.add_argument("--json", action="store_true", help="one JSON object per line")
    args = parser.parse_args()
    for path in args.files:
        s = state_of(path)
        scale = 1.0 if args.si else 1.0 / LENGTH
        s["extent"] = [e * scale for e in s["extent"]]
        s["units"] = "m" if args.si else "mm"
        if args.json:
            print(json.dumps(s))
        else:
            ex = " x ".join(f"{e:.5g}" for e in s["extent"])
            print(f"{path}: N {s['particles']}, walls {ex} {s['units']}, "
                  f"nu {s['volume_fraction']:.4f}, C {s['coordination_number']:.3f}, "
                  f"with the walls' {s['wall_contacts']} contacts {s['coordination_with_walls']:.3f}")


if __name__ == "__main__":
    sys.exit(main())
