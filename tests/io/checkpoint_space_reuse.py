#!/usr/bin/python3
"""A run file whose checkpoint is replaced at every sample reuses the space of the
checkpoints it replaced: each new checkpoint is written before the old one goes, into
the space its predecessor's predecessor left, so the file exceeds its data by two thirds
of a checkpoint (the freed one, less the pieces the next write took from it).

  checkpoint_space_reuse.py GRANWAVE SOURCE_DIR WORK_DIR

The 4x4x10000 bar (160,000 particles) for 10 steps, a checkpoint at each of its 3
samples. When the checkpoint's attributes were written before its arrays, their object
header block split the freed space, one array no longer fitted and went to the end of the
file: the file exceeded its data by a whole checkpoint (325 MB against 286 MB here, 2029
against 1789 MB for the 1M-particle bar; 1.01 against 0.67 checkpoints at both sizes).
"""
import os
import subprocess
import sys

import h5py


def storage_of(group):
    sizes = []
    group.visititems(lambda name, item: sizes.append(item.id.get_storage_size())
                     if isinstance(item, h5py.Dataset) else None)
    return sum(sizes)


def main(granwave, source, work):
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "space_reuse.h5")
    for stale in (out, out + ".partial"):
        if os.path.exists(stale):
            os.remove(stale)
    subprocess.run([granwave, "run", os.path.join(source, "inputs/fcc_p_wave.toml"), "--out", out,
                    "--set", "packing.layers=10000", "--set", "run.duration=2e-6",
                    "--set", "output.checkpoint_every=1", "--set", "output.progress=false",
                    "--quiet"], check=True, stdout=subprocess.DEVNULL)
    with h5py.File(out, "r") as f:
        data = storage_of(f)
        checkpoint = storage_of(f["checkpoint"])
        checkpoints = int(f["checkpoint"].attrs["samples_written"])
    size = os.path.getsize(out)
    spare = (size - data) / checkpoint
    print(f"file {size / 1e6:.1f} MB, data {data / 1e6:.1f} MB, one checkpoint "
          f"{checkpoint / 1e6:.1f} MB, {checkpoints} checkpoints written: the file exceeds "
          f"its data by {spare:.2f} checkpoints")
    os.remove(out)
    if checkpoints < 3:
        print("expected a checkpoint at each of 3 samples")
        return 1
    # 0.67 when the space is reused, 1.0 when one array of each checkpoint is not.
    return 0 if spare <= 0.85 else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
