#!/usr/bin/env bash
# Walls under MPI (issue 17): the walled loose box (tests/parallel/walled_loose_box.toml:
# pressure walls, Luding's frictional law, contacts forming and breaking) gives the
# one-process run file bit for bit, /checkpoint (walls' state and wall_history) included:
#   wall_ranks.sh GRANWAVE INPUT ranks N WORKDIR
# or, written on FIRST ranks up to half the run and continued with --resume on SECOND
# ranks, the uninterrupted one-process run (/checkpoint but for the neighbour list's
# entries that do not touch):
#   wall_ranks.sh GRANWAVE INPUT resume FIRST SECOND WORKDIR
# Either way the one-process run must show what the test is about: walls that moved,
# wall contacts, and contacts that opened and closed.
set -euo pipefail
granwave=$1 input=$2 mode=$3
here=$(dirname "$0")
common=(--set output.progress=false --set output.checkpoint_every=9 --set output.snapshot_every=25)
launch() {
  if [ "$1" -eq 1 ]; then shift; "$@"; else local n=$1; shift; mpirun --oversubscribe -n "$n" "$@"; fi
}
case $mode in
  ranks)
    ranks=$4 work=$5
    rm -rf "$work" && mkdir -p "$work"
    "$granwave" run "$input" "${common[@]}" --out "$work/serial.h5" > /dev/null
    launch "$ranks" "$granwave" run "$input" "${common[@]}" --out "$work/ranks.h5" > /dev/null
    /usr/bin/python3 "$here/compare_run_files.py" --checkpoint "$work/serial.h5" "$work/ranks.h5"
    ;;
  resume)
    first=$4 second=$5 work=$6
    rm -rf "$work" && mkdir -p "$work"
    "$granwave" run "$input" "${common[@]}" --out "$work/serial.h5" > /dev/null
    launch "$first" "$granwave" run "$input" "${common[@]}" --set run.duration=1.5e-4 \
      --out "$work/ranks.h5" > /dev/null
    launch "$second" "$granwave" run "$input" "${common[@]}" --out "$work/ranks.h5" --resume \
      > /dev/null
    /usr/bin/python3 "$here/compare_run_files.py" "$work/serial.h5" "$work/ranks.h5"
    # The final /checkpoint too, but for the neighbour list: the resumed run rebuilt it at
    # the resume, so it lists other pairs that do not touch. The particles, the walls'
    # state and wall_history, and every touching pair with its history must be the same.
    /usr/bin/python3 - "$work/serial.h5" "$work/ranks.h5" <<'PYTHON'
import sys

import h5py
import numpy as np

LIST = {"owner_id", "partner_id", "shift", "touching", "history"}


def state(path):
    with h5py.File(path, "r") as f:
        c = f["checkpoint"]
        arrays = {name: c[name][()] for name in c if name not in LIST}
        arrays.update({f"@{name}": np.asarray(value) for name, value in c.attrs.items()})
        on = c["touching"][()] == 1
        pairs = np.stack([c["owner_id"][()][on], c["partner_id"][()][on]], axis=1)
        arrays["touching pairs"] = pairs
        arrays["touching history"] = c["history"][()][on]
        arrays["touching shift"] = c["shift"][()][on]
    return arrays


a, b = state(sys.argv[1]), state(sys.argv[2])
differ = sorted(k for k in a.keys() | b.keys()
                if k not in a or k not in b or a[k].shape != b[k].shape
                or a[k].tobytes() != b[k].tobytes())
for k in differ:
    print(f"/checkpoint differs: {k}")
print(f"/checkpoint without the non-touching list entries: {len(differ)} items differ "
      f"({len(a['touching pairs'])} touching entries, {', '.join(k for k in sorted(a) if 'wall' in k)})")
sys.exit(1 if differ else 0)
PYTHON
    ;;
  *) echo "unknown mode $mode" >&2; exit 2 ;;
esac
/usr/bin/python3 - "$work/serial.h5" <<'PYTHON'
import sys

import h5py
import numpy as np

with h5py.File(sys.argv[1], "r") as f:
    g = f["signals/global"]
    moved = {w: float(np.ptp(g[f"wall_{w}_position"][()])) for w in ("x_upper", "y_upper", "z_upper")}
    touching = max(float(g[f"wall_{w}_contacts"][()].max())
                   for w in ("x_lower", "x_upper", "y_lower", "y_upper", "z_lower", "z_upper"))
    clapping = float(g["clapping"][-1])
    contacts = g["n_contacts"][()]
    state = f["checkpoint"]
    history = state["wall_history"].shape if "wall_history" in state else None
problems = []
for wall, distance in moved.items():
    if distance < 1e-6:
        problems.append(f"pressure wall {wall} moved only {distance:g} m")
if touching < 1:
    problems.append("no particle ever touched a wall")
if clapping < 10 or contacts.max() < 5:
    problems.append(f"contacts: {clapping:g} openings and closings, at most {contacts.max():g}")
if history is None or history[1] == 0:
    problems.append(f"/checkpoint has no wall_history ({history})")
print("; ".join(problems) if problems else
      f"walls moved {', '.join(f'{w} {d:.3g} m' for w, d in moved.items())}; up to "
      f"{touching:g} particles on a wall; {clapping:g} contact openings and closings, up to "
      f"{contacts.max():g} contacts; wall_history {history}")
sys.exit(1 if problems else 0)
PYTHON
