#!/usr/bin/env bash
# A random_loose gas (frictional linear contacts) runs to the end in one process and under
# mpirun -n 3, with the same bits in /signals, /packing and the particle snapshots while
# particles collide and cross the slab boundaries; it starts with no contact, gains some
# and keeps the total momentum at zero.
# usage: random_loose_ranks.sh GRANWAVE INPUT.toml WORKDIR
set -euo pipefail
granwave=$1 input=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
common=(--set output.progress=false --set output.snapshot_every=20)
"$granwave" run "$input" "${common[@]}" --out "$work/serial.h5" > /dev/null
mpirun -n 3 --oversubscribe "$granwave" run "$input" "${common[@]}" \
  --out "$work/ranks3.h5" > /dev/null
/usr/bin/python3 "$(dirname "$0")/compare_run_files.py" "$work/serial.h5" "$work/ranks3.h5"
/usr/bin/python3 - "$work/serial.h5" <<'PYTHON'
import sys

import h5py
import numpy as np

with h5py.File(sys.argv[1], "r") as f:
    contacts = f["signals/global/n_contacts"][()]
    snapshots = [f["snapshots"][name] for name in sorted(f["snapshots"])]
    momenta = [(s["radius"][()] ** 3) @ s["velocity"][()] for s in snapshots]
    scale = (snapshots[0]["radius"][()] ** 3) @ np.abs(snapshots[0]["velocity"][()])
problems = []
if contacts[0] != 0:
    problems.append(f"{contacts[0]:g} contacts at t = 0 (the lattice must start apart)")
if contacts.max() < 2:
    problems.append(f"at most {contacts.max():g} contacts during the run: the gas never collided")
# Mass is density x 4/3 pi r^3 with one density: r^3 weights stand for it. Contact forces
# come in equal and opposite pairs, so the momentum stays zero to rounding.
worst = max(np.abs(p).max() for p in momenta) / scale.max()
if worst > 1e-12:
    problems.append(f"total momentum {worst:g} of its scale (sum m |v|) in a snapshot")
print("; ".join(problems) if problems else
      f"contacts: 0 at start, up to {contacts.max():g}; momentum within {worst:.1e} of zero "
      f"in {len(momenta)} snapshots")
sys.exit(1 if problems else 0)
PYTHON
