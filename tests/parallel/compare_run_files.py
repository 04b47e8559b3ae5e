#!/usr/bin/python3
"""Exits 0 when two granwave run files hold bitwise identical /signals and /packing (and
/snapshots when either has them; with --checkpoint also the final /checkpoint state when
either has one), datasets and attributes alike.
Usage: compare_run_files.py [--checkpoint] A.h5 B.h5"""
import sys

import h5py
import numpy as np


# Dimension-scale attributes hold object references: file addresses, not values.
ADDRESS_ATTRIBUTES = {"DIMENSION_LIST", "REFERENCE_LIST"}


def attributes(item, path):
    for name, value in item.attrs.items():
        if name not in ADDRESS_ATTRIBUTES:
            yield f"{path}@{name}", np.asarray(value)


def datasets(group, prefix=""):
    """Every dataset under the group, and every attribute of it and of what is under it
    (as PATH@NAME, but for dimension-scale references), as arrays."""
    yield from attributes(group, prefix)
    for name, item in group.items():
        path = f"{prefix}/{name}"
        if isinstance(item, h5py.Group):
            yield from datasets(item, path)
        else:
            yield path, item[()]
            yield from attributes(item, path)


def main(a_path, b_path, checkpoint=False):
    with h5py.File(a_path, "r") as a, h5py.File(b_path, "r") as b:
        if int(a.attrs["complete"]) != 1 or int(b.attrs["complete"]) != 1:
            print("incomplete run file")
            return 1
        differences = 0
        groups = ["signals", "packing"]
        if "snapshots" in a or "snapshots" in b:
            groups.append("snapshots")
        if checkpoint and ("checkpoint" in a or "checkpoint" in b):
            groups.append("checkpoint")
        for group in groups:
            if group not in a or group not in b:
                print(f"{group}: only in one file")
                return 1
            left = dict(datasets(a[group], "/" + group))
            right = dict(datasets(b[group], "/" + group))
            if left.keys() != right.keys():
                print(f"{group}: different datasets")
                return 1
            for path, value in left.items():
                other = right[path]
                same = value.shape == other.shape and value.tobytes() == other.tobytes()
                if not same:
                    print(f"differs: {path}")
                    differences += 1
        print(f"{b_path} ({b.attrs['mpi_ranks']} ranks) vs {a_path}: {differences} datasets differ")
        return 1 if differences else 0


if __name__ == "__main__":
    args = sys.argv[1:]
    with_checkpoint = "--checkpoint" in args
    paths = [a for a in args if a != "--checkpoint"]
    sys.exit(main(paths[0], paths[1], with_checkpoint))
