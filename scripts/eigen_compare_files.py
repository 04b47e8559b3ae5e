"""The files scripts/eigen_compare.py reads, each checked for what it must be: an eigen
file with every mode, a run file of the same packing, a lattice file along z. Anything
else ends the script with a message on stderr and exit status 2."""
import os
import sys

import h5py
import numpy as np


def refuse(message):
    print(f"eigen_compare: {message}", file=sys.stderr)
    sys.exit(2)


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def open_kind(path, kinds, what):
    if not os.path.isfile(path):
        refuse(f"{path}: no such file")
    try:
        f = h5py.File(path, "r")
    except OSError as error:
        refuse(f"{path}: not an HDF5 file ({error})")
    kind = text(f.attrs.get("kind", ""))
    if kind not in kinds:
        refuse(f"{path} is not {what} (kind {kind or 'none'}, expected {kinds[0]})")
    if int(f.attrs.get("complete", 0)) != 1:
        refuse(f"{path} is incomplete (the command that wrote it did not finish)")
    return f


def read_eigen(path):
    with open_kind(path, ["granwave_eigen"], "an eigen file (`granwave eigen --out`)") as f:
        g = f["eigen"]
        if text(g.attrs["method"]) != "all" or "dispersion" not in g:
            refuse(f"{path}: needs every mode and its dispersion amplitudes (eigen.method = "
                   f"\"all\"), got method \"{text(g.attrs['method'])}\"")
        if "participation_ratio" not in g or "particle_position" not in g:
            refuse(f"{path}: no /eigen/participation_ratio or particle_position (written by an "
                   "older build); rerun granwave eigen")
        d = g["dispersion"]
        return {"path": path, "frequency": g["frequency"][:], "pr": g["participation_ratio"][:],
                "id": g["dof_particle_id"][:], "position": g["particle_position"][:],
                "radius": g["particle_radius"][:], "length": float(d.attrs["length"]),
                "longitudinal": d["longitudinal"][:], "transverse": d["transverse"][:],
                "edges": g["dos/edges"][:], "counts": g["dos/counts"][:]}


def read_run(path):
    with open_kind(path, ["granwave_run"], "a run file (`granwave run --out`)") as f:
        s, p = f["signals"], f["packing"]
        return {"path": path, "time": s["time"][:], "v_z": s["v_z"][:], "v_x": s["v_x"][:],
                "id": p["id"][:], "radius": p["radius"][:], "position": p["position0"][:],
                "fixed": p["fixed"][:]}


def read_lattice(path):
    with open_kind(path, ["granwave_lattice", "lattice"], "a lattice file (`granwave lattice`)") as f:
        g = f["lattice"]
        if not np.allclose(g.attrs["direction"], [0.0, 0.0, 1.0]):
            refuse(f"{path}: the branches must be along z (lattice direction "
                   f"{list(g.attrs['direction'])})")
        labels = text(g.attrs["labels"]).split()
        freq = g["frequency"][:]
        return {"k": g["k"][:], "P": freq[:, labels.index("P")], "S": freq[:, labels.index("S")]}


def check_same_packing(e, r):
    """The run must start from the eigen file's frozen packing: the same free particles,
    radii and positions (bitwise when both loaded one packing file; 1e-9 a tolerated)."""
    why = f"{r['path']} is not a run of the packing of {e['path']}"
    free = r["fixed"] == 0
    if free.sum() != len(e["id"]) or np.any(r["fixed"] != 0):
        refuse(f"{why}: it has {int(free.sum())} free and {int((~free).sum())} fixed particles, "
               f"the eigen file {len(e['id'])} free (load both from one packing file)")
    order = np.argsort(r["id"])
    where = order[np.searchsorted(r["id"], e["id"], sorter=order)]
    if np.any(r["id"][where] != e["id"]):
        refuse(f"{why}: the particle ids differ")
    scale = np.max(e["radius"])
    dr = np.max(np.abs(r["radius"][where] - e["radius"]))
    dx = np.max(np.abs(r["position"][where] - e["position"]))
    if dr > 1e-9 * scale or dx > 1e-9 * scale:
        refuse(f"{why}: radii differ by up to {dr:.3g} m, positions by {dx:.3g} m "
               "(load both from one packing file: packing.type = \"file\", packing.path)")
