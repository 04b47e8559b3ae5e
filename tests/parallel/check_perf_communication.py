#!/usr/bin/env python3
"""/perf/communication of a run file of an open bar (not periodic in z) on RANKS ranks:
every step without a rebuild each rank refreshes its ghosts from each z neighbour it has,
so the halo update sends 2 (RANKS - 1) messages per such step in all; no exchange among all ranks happened
(the bar moves far less than a slab); a one-process file has no traffic at all.

usage: check_perf_communication.py RUN.h5 RANKS
"""
import sys

import h5py

path, ranks = sys.argv[1], int(sys.argv[2])
problems = []
with h5py.File(path, "r") as f:
    perf = f["perf"]
    steps = int(perf.attrs["steps"])
    c = perf["communication"]
    names = [n.decode() if isinstance(n, bytes) else str(n) for n in c["exchange"][()]]
    if names != ["rebuild", "halo_update", "neighbour_exchange", "general"]:
        problems.append(f"exchange rows {names}")
    row = {n: {k: int(c[k][i]) for k in ("messages_sum", "messages_max", "bytes_sum", "bytes_max")}
           for i, n in enumerate(names)}
    counts = dict(c.attrs)
    samples = f["signals/time"].shape[0]
halo = row.get("halo_update", {})
updates = steps - counts.get("rebuilds", 0)
want = updates * 2 * (ranks - 1)
if halo.get("messages_sum") != want:
    problems.append(f"halo_update messages {halo.get('messages_sum')}, expected {want}")
if ranks > 1 and halo.get("messages_max") != updates * min(2, ranks - 1):
    problems.append(f"halo_update messages of the busiest rank {halo.get('messages_max')}")
if ranks > 1 and not 0 < halo.get("bytes_max", 0) <= halo.get("bytes_sum", 0):
    problems.append(f"halo_update bytes {halo}")
for key in ("general_migrations", "general_halo_rebuilds", "general_layer_reductions"):
    if counts.get(key) != 0:
        problems.append(f"{key} = {counts.get(key)}")
if row.get("general", {}).get("bytes_sum", -1) != 0:
    problems.append(f"general traffic {row.get('general')}")
# One layer reduction per sample after the first (taken before the loop began).
if counts.get("layer_reductions", 0) < samples - 1:
    problems.append(f"{counts.get('layer_reductions')} layer reductions for {samples} samples")
if ranks == 1 and any(r["messages_sum"] for r in row.values()):
    problems.append(f"traffic in a one-process run: {row}")
print("; ".join(problems) if problems else
      f"/perf/communication on {ranks} ranks: {halo['messages_sum']} halo messages in {steps} "
      f"steps ({halo['bytes_sum']} B), {counts['rebuilds']} rebuilds, "
      f"{counts['layer_reductions']} layer reductions, no general exchange")
sys.exit(1 if problems else 0)
