"""Pieces of the LAMMPS cross-check (docs/crosscheck-lammps.md): reading a granwave run
file, mapping its input onto lammps_granular.in's variables, writing the LAMMPS data file
and reading LAMMPS's per-layer chunk averages.

The mapping refuses every granwave setting LAMMPS cannot express exactly, rather than
approximating it: a cross-check that silently compares two different models is worse
than none.
"""

import math
import os
import subprocess
import time
import tomllib

import h5py
import numpy as np

# granwave /signals field -> column of the LAMMPS chunk file (after "chunk count").
FIELDS = ("v_x", "v_y", "v_z", "w_x", "w_y", "w_z")


class SetupError(Exception):
    pass


def run(cmd, log_path, cwd):
    """Runs cmd with stdout+stderr to log_path; returns the wall time, raises on failure."""
    t0 = time.monotonic()
    with open(log_path, "w") as log:
        proc = subprocess.run(cmd, cwd=cwd, stdout=log, stderr=subprocess.STDOUT)
    elapsed = time.monotonic() - t0
    if proc.returncode != 0:
        with open(log_path) as log:
            tail = "".join(log.readlines()[-20:])
        raise SetupError(f"{' '.join(cmd)} failed with exit status {proc.returncode} "
                         f"(log {log_path}):\n{tail}")
    return elapsed


def read_run_file(path):
    with h5py.File(path, "r") as f:
        if int(f.attrs.get("complete", 0)) != 1:
            raise SetupError(f"{path}: run file not marked complete")
        p = f["packing"]
        g = f["signals/global"]
        return {
            "cfg": tomllib.loads(f.attrs["input"]),
            "id": p["id"][...],
            "radius": p["radius"][...],
            "position0": p["position0"][...],
            "layer": p["layer"][...].astype(np.int64),
            "fixed": p["fixed"][...].astype(bool),
            "box_lo": np.asarray(p.attrs["box_lo"], dtype=float),
            "box_hi": np.asarray(p.attrs["box_hi"], dtype=float),
            "time": f["signals/time"][...],
            "signals": {k: f["signals"][k][...] for k in FIELDS},
            "ekin": g["ekin"][...],
            "epot": g["epot"][...],
            # Where each wall stood at t = 0 (walls placed against the packing by granwave).
            "wall_start": {k[len("wall_"):-len("_position")]: float(g[k][0])
                           for k in g if k.startswith("wall_") and k.endswith("_position")},
        }


def _monodisperse(run, why):
    r = run["radius"]
    if r.max() != r.min():
        raise SetupError(f"{why} needs equal radii (LAMMPS's coefficient is per pair style, "
                         f"granwave's per contact); radii span {r.min():.17g}..{r.max():.17g}")
    return float(r[0])


def pair_style(run):
    """The pair_style line (without 'pair_style') that reproduces granwave's contact law."""
    contact = run["cfg"].get("contact", {})
    law = contact.get("normal", "linear")
    kt = float(contact.get("kt", 0.0))
    gamma_n = float(contact.get("gamma_n", 0.0))
    gamma_t = float(contact.get("gamma_t", 0.0))
    if law not in ("linear", "hertz"):
        raise SetupError(f"contact.normal = '{law}' has no LAMMPS pair style "
                         "(luding: tests/contact/luding_cycles_test.cpp instead)")
    if contact.get("lever_arm", "contact_point") != "radius" and kt > 0.0:
        print("NOTE: contact.lever_arm is not 'radius': LAMMPS's lever arm is the full "
              "radius, expect O(delta/a) differences")
    if gamma_t > 0.0 and kt == 0.0:
        raise SetupError("contact.gamma_t > 0 with kt = 0: LAMMPS damps only with a spring")

    # LAMMPS's dashpots are per unit effective mass: F = meff gamma v, meff = m_i m_j/(m_i+m_j).
    # A constant granwave gamma (kg/s) is one LAMMPS gamma only if meff is the same for every
    # pair; with fix-less (never integrated) fixed atoms LAMMPS still uses mi mj/(mi+mj).
    g_n = g_t = 0.0
    if gamma_n > 0.0 or gamma_t > 0.0:
        a = _monodisperse(run, "a dashpot")
        m = float(run["cfg"]["particles"]["density"]) * 4.0 / 3.0 * math.pi * a ** 3
        g_n, g_t = gamma_n / (m / 2.0), gamma_t / (m / 2.0)
    dampflag = 1 if g_t > 0.0 else 0  # dampflag 0 makes LAMMPS drop gamma_t altogether

    xmu = 0.0
    if kt > 0.0:
        mu_s, mu_d = float(contact.get("mu_s", 0.5)), float(contact.get("mu_d", 0.5))
        if mu_s != mu_d:
            raise SetupError(f"LAMMPS has one friction coefficient: need contact.mu_s = mu_d, "
                             f"got {mu_s}, {mu_d}")
        xmu = mu_s

    if law == "linear":
        kn = float(contact.get("kn", 1.0e5))
        style = "gran/hooke/history" if kt > 0.0 else "gran/hooke"
    else:
        # gran/hertz/history multiplies Kn (and Kt, and both dashpots) by sqrt(delta R_eff):
        # F = Kn sqrt(R_eff) delta^1.5, so Kn = k_H / sqrt(R_eff), R_eff = a/2 for equal spheres.
        if kt > 0.0 or gamma_n > 0.0:
            raise SetupError("hertz cross-check: LAMMPS scales Kt and the dashpots by "
                             "sqrt(delta R_eff), granwave does not; need kt = gamma_n = 0")
        a = _monodisperse(run, "hertz")
        kn = float(contact.get("kh", 4.5e7)) / math.sqrt(a / 2.0)
        style = "gran/hertz/history"
    return f"{style} {kn!r} {kt!r} {g_n!r} {g_t!r} {xmu!r} {dampflag}"


def lammps_variables(run):
    """The -var values for lammps_granular.in; refuses setups it cannot represent."""
    cfg = run["cfg"]
    periodic = set(cfg.get("packing", {}).get("periodic", ["x", "y"]))
    if periodic != {"x", "y"}:
        raise SetupError(f"cross-check needs packing.periodic = ['x', 'y'], got {sorted(periodic)}")
    source = cfg.get("source", {})
    if source.get("type", "velocity_pulse") != "velocity_pulse":
        raise SetupError("cross-check needs source.type = 'velocity_pulse'")
    vel = [float(v) for v in source.get("velocity", [0.0, 0.0, 0.01])]
    omega = [float(v) for v in source.get("angular_velocity", [0.0, 0.0, 0.0])]
    background = cfg.get("background", {})
    gamma_b = float(background.get("gamma_b", 0.0))
    gamma_br = float(background.get("gamma_br", 0.0))
    langevin_damp = 0.0
    if gamma_br != 0.0:
        # fix viscous damps forces only. fix langevin at T = 0 (its random part is then
        # exactly 0) with `omega yes` damps both: F = -(m/damp) v and
        # T = -(10/3) I/damp w = -(4/3) m a^2/damp w, i.e. granwave's gamma_b = m/damp and
        # gamma_br = (4/3) m/damp. One damp serves both only if gamma_br = 4/3 gamma_b.
        a = _monodisperse(run, "background damping with fix langevin")
        if abs(gamma_br - 4.0 / 3.0 * gamma_b) > 1e-12 * gamma_br:
            raise SetupError("background.gamma_br: LAMMPS (fix langevin, omega yes) can only "
                             f"express gamma_br = 4/3 gamma_b, got {gamma_br} and {gamma_b}")
        m = float(cfg["particles"]["density"]) * 4.0 / 3.0 * math.pi * a ** 3
        langevin_damp, gamma_b = m / gamma_b, 0.0

    dt = float(cfg["run"]["dt"])
    interval = float(cfg["output"]["interval"])
    nevery = round(interval / dt)
    if nevery < 1 or abs(nevery * dt - interval) > 1e-9 * interval:
        raise SetupError(f"output.interval {interval} is not a multiple of run.dt {dt}")
    nsteps = round(float(cfg["run"]["duration"]) / dt)

    layer, fixed = run["layer"], run["fixed"]
    n_layers = int(layer.max()) + 1
    fixed_layers = sorted(set(layer[fixed].tolist()))
    for l in fixed_layers:
        if not fixed[layer == l].all():
            raise SetupError(f"layer {l} is only partly fixed; the LAMMPS input fixes whole layers")
    source_layer = int(source.get("layer", 1))
    if source_layer in fixed_layers:
        raise SetupError("the source layer is fixed")
    return {
        "pair": pair_style(run),
        "dt": repr(dt),
        "nsteps": str(nsteps),
        "nevery": str(nevery),
        "source_type": str(source_layer + 1),
        "source_v": " ".join(repr(v) for v in vel),
        "source_w": " ".join(repr(v) for v in omega),
        "gamma_b": repr(gamma_b),
        "langevin_damp": repr(langevin_damp),
        "fixed_types": " ".join(str(l + 1) for l in fixed_layers) or "none",
        "has_fixed": "1" if fixed_layers else "0",
        "walls": wall_fix(run),
        "use_walls": "0" if wall_fix(run) == "none" else "1",
    }, n_layers, fixed_layers


def wall_fix(run):
    """The fix wall/gran arguments (after 'wall/gran') for granwave's two z walls, or 'none'.

    granwave's wall law is the particle law with the wall's own kt and mu; LAMMPS's
    wall/gran takes the same Hooke parameters (dashpots per unit mass: meff = m for a
    wall). Only fixed z walls are expressible here."""
    walls = run["cfg"].get("walls", {})
    if not walls:
        return "none"
    if set(walls) != {"z_lower", "z_upper"}:
        raise SetupError(f"cross-check walls: only z_lower and z_upper, got {sorted(walls)}")
    params = []
    for name in ("z_lower", "z_upper"):
        w = walls[name]
        if w.get("control", "fixed") != "fixed":
            raise SetupError(f"walls.{name}: only fixed walls have a LAMMPS counterpart here")
        params.append((float(w.get("kt", 0.0)), float(w.get("mu", 0.0))))
    if params[0] != params[1]:
        raise SetupError("cross-check walls: one fix wall/gran needs equal kt and mu on both")
    contact = run["cfg"].get("contact", {})
    if float(contact.get("gamma_n", 0.0)) > 0.0 or float(contact.get("gamma_t", 0.0)) > 0.0:
        raise SetupError("cross-check walls: dashpots are not mapped onto fix wall/gran")
    if contact.get("normal", "linear") != "linear":
        raise SetupError("cross-check walls: only the linear law (wall/gran hooke)")
    kn = float(contact.get("kn", 1.0e5))
    kt, mu = params[0]
    style = "hooke/history" if kt > 0.0 else "hooke"
    lo, hi = run["wall_start"]["z_lower"], run["wall_start"]["z_upper"]
    return f"{style} {kn!r} {kt!r} 0.0 0.0 {mu!r} 0 zplane {lo!r} {hi!r}"


def write_data_file(path, run, n_types, shift_z=0.0):
    """LAMMPS data file: one atom per particle, type = layer + 1, exact diameter and density.

    Periodic x and y coordinates are wrapped into the box here (a relaxed packing's are not
    wrapped); shift_z moves everything along z, for the round-off study only."""
    density = float(run["cfg"]["particles"]["density"])
    lo, hi = run["box_lo"].copy(), run["box_hi"].copy()
    pos = run["position0"].copy()
    for d in (0, 1):
        length = hi[d] - lo[d]
        pos[:, d] -= np.floor((pos[:, d] - lo[d]) / length) * length
    if np.any(pos < lo) or np.any(pos >= hi):
        raise SetupError("a particle lies outside the run file's box")
    if shift_z:
        pos[:, 2] += shift_z
        lo[2] += shift_z
        hi[2] += shift_z
    with open(path, "w") as out:
        out.write("granwave /packing -> LAMMPS atom_style sphere (type = layer + 1)\n\n")
        out.write(f"{len(pos)} atoms\n{n_types} atom types\n\n")
        for d, name in enumerate("xyz"):
            out.write(f"{lo[d]:.17g} {hi[d]:.17g} {name}lo {name}hi\n")
        out.write("\nAtoms # sphere\n\n")
        for i in range(len(pos)):
            # 2 r is exact in binary and LAMMPS halves it back exactly; %.17g round-trips.
            out.write(f"{int(run['id'][i]) + 1} {int(run['layer'][i]) + 1} "
                      f"{2.0 * run['radius'][i]:.17g} {density:.17g} "
                      f"{pos[i, 0]:.17g} {pos[i, 1]:.17g} {pos[i, 2]:.17g}\n")


def read_ave_chunk(path, n_chunks):
    """fix ave/chunk file -> (steps [T], {field: [T, n_chunks]}), chunk c at column c-1."""
    steps, rows = [], []
    with open(path) as f:
        lines = [ln.split() for ln in f if ln.strip() and not ln.startswith("#")]
    i = 0
    while i < len(lines):
        step, n = int(lines[i][0]), int(lines[i][1])
        if n != n_chunks:
            raise SetupError(f"{path}: step {step} has {n} chunks, expected {n_chunks}")
        block = np.zeros((len(FIELDS), n_chunks))
        for ln in lines[i + 1:i + 1 + n]:
            # columns: chunk count vx vy vz omegax omegay omegaz
            block[:, int(ln[0]) - 1] = [float(x) for x in ln[2:2 + len(FIELDS)]]
        steps.append(step)
        rows.append(block)
        i += 1 + n
    data = np.array(rows)
    return np.array(steps), {k: data[:, c, :] for c, k in enumerate(FIELDS)}


def run_lammps(lammps, template, workdir, data_file, variables, tag):
    """Runs the template on data_file; returns (wall time, chunk file)."""
    chunk_file = os.path.join(workdir, f"layers_{tag}.txt")
    if os.path.exists(chunk_file):
        os.remove(chunk_file)
    cmd = [lammps, "-nocite", "-in", template,
           "-log", os.path.join(workdir, f"log_{tag}.lammps"), "-screen", "none",
           "-var", "datafile", data_file, "-var", "chunkfile", chunk_file]
    for k, v in variables.items():
        # One argument per value: LAMMPS splits "-var k a b" into an index list, but
        # keeps "a b" in one argument as one string, substituted as text by ${k}.
        cmd += ["-var", k, v]
    elapsed = run(cmd, os.path.join(workdir, f"lammps_{tag}.out"), workdir)
    return elapsed, chunk_file


def relative_l2(a, ref):
    norm = np.linalg.norm(ref)
    return np.linalg.norm(a - ref) / norm if norm > 0 else math.inf
