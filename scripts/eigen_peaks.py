#!/usr/bin/python3
"""Explains the DOS peaks of a regular periodic FCC bar from its Bloch frequencies.

  /usr/bin/python3 scripts/eigen_peaks.py EIGEN.h5 [--nx 4 --ny 4 --layers 200]

For every wave vector the periodic box allows, k = 2 pi (p/(nx s), q/(ny s), r/(layers h)),
the three frequencies of the nearest-neighbour FCC dynamical matrix (central springs k_n,
the lattice of docs/theory.md) are computed independently of granwave's assembly. The
script prints how many of the eigen file's modes these reproduce, and for each of the
largest DOS peaks which (p, q) family, polarisation and wavelength along z (in layers)
puts its modes there.
"""
import argparse
import sys
import tomllib

import h5py
import numpy as np


def bloch(nx, ny, layers, s, kn, m):
    h = s / np.sqrt(2.0)
    d = [(sx * s, 0, 0) for sx in (-1, 1)] + [(0, sy * s, 0) for sy in (-1, 1)]
    d += [(sx * s / 2, sy * s / 2, sz * h) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    d = np.array(d, dtype=float)
    rows = []
    for p in range(nx):
        for q in range(ny):
            for r in range(layers):
                k = 2 * np.pi * np.array([p / (nx * s), q / (ny * s), r / (layers * h)])
                w = (1 - np.cos(d @ k)) * kn / m / s**2
                dyn = (d.T * w) @ d
                val, vec = np.linalg.eigh(dyn)
                for j in range(3):
                    pol = "xyz"[int(np.argmax(np.abs(vec[:, j])))]
                    rows.append((np.sqrt(max(val[j], 0)) / (2 * np.pi), p, q, r, pol))
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("file")
    ap.add_argument("--peaks", type=int, default=3)
    a = ap.parse_args()
    with h5py.File(a.file, "r") as f:
        # Eigen files of older builds have no kind; /eigen marks them.
        kind = f.attrs.get("kind", "granwave_eigen" if "eigen" in f else "")
        if kind != "granwave_eigen":
            print(f"eigen_peaks: {a.file} is not an eigen file (kind {kind or 'none'}); it "
                  f"reads the files of `granwave eigen --out` (granwave_eigen)", file=sys.stderr)
            sys.exit(2)
        cfg = tomllib.loads(f.attrs["input"])
        freq = f["eigen/frequency"][:]
        edges = f["eigen/dos/edges"][:]
        counts = f["eigen/dos/counts"][:]
    pk, c = cfg["packing"], cfg["contact"]
    a0, rho = pk["radius"], cfg["particles"]["density"]
    m = rho * 4 / 3 * np.pi * a0**3
    s = 2 * a0 - pk["overlap"]
    rows = bloch(pk["nx"], pk["ny"], pk["layers"], s, c["kn"], m)
    exact = np.sort([r[0] for r in rows])
    if len(exact) == len(freq):
        rel = np.abs(exact**2 - freq**2).max() / exact.max() ** 2
        print(f"{len(freq)} modes; largest |omega_eigen^2 - omega_Bloch^2| / omega_max^2 = {rel:.3g}")
    peaks = np.argsort(counts)[::-1][: a.peaks]
    for b in peaks:
        lo, hi = edges[b], edges[b + 1]
        inside = [r for r in rows if lo <= r[0] < hi]
        fam = {}
        for f_, p, q, r, pol in inside:
            lz = pk["layers"] / min(r, pk["layers"] - r) if r else np.inf
            key = (min(p, pk["nx"] - p), min(q, pk["ny"] - q), pol)
            fam.setdefault(key, []).append(lz)
        print(f"peak {0.5 * (lo + hi) / 1e3:.2f} kHz: {int(counts[b])} modes")
        for key, lz in sorted(fam.items(), key=lambda kv: -len(kv[1]))[:4]:
            print(f"   {len(lz):4d} modes from (p,q)=({key[0]},{key[1]}) polarised {key[2]}, "
                  f"z-wavelength {min(lz):.2f}..{max(lz):.2f} layers")


if __name__ == "__main__":
    main()
