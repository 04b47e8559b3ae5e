"""The hand-written and the file-damage cases of reliability_survey.py."""
import os
import shutil

import h5py
import numpy as np


def _case(*args, **kwargs):
    from reliability_survey import Case
    return Case(*args, **kwargs)


def _write(work, name, text):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def _copy(src, work, name):
    path = os.path.join(work, name)
    shutil.copyfile(src, path)
    return path


def _without_line(text, start):
    return "\n".join(line for line in text.splitlines() if not line.startswith(start)) + "\n"


def _periodic_bar(reference, method):
    text = open(reference).read().replace("layers = 200", "layers = 4")
    text = text.replace('periodic = ["x", "y"]', 'periodic = ["x", "y", "z"]')
    text = text.replace("fixed_layers = [0, -1]", "fixed_layers = []")
    return text + f'\n[eigen]\nmethod = "{method}"\n'


def fixed_cases(reference, short, files):
    """Command-line misuse, outputs that would overwrite inputs, runs that blow up, sizes
    beyond the machine, failing writes and bad PETSc options."""
    ref_text = open(reference).read()
    poly = files["poly"]
    out = ["--out", "{dir}/o.h5"]
    cases = []

    def add(category, name, argv, must_fail=True, setup=None):
        cases.append(_case(category, name, argv, must_fail, setup))

    cli = "command line: misuse"
    for name, argv in [
            ("no input", ["run"]), ("unknown subcommand", ["frobnicate"]),
            ("unknown option", ["run", reference, "--bogus"] + out),
            ("--set without =", ["run", reference, "--set", "noequals"] + out),
            ("--set empty key", ["run", reference, "--set", "=3"] + out),
            ("--set a..b", ["run", reference, "--set", "a..b=1"] + out),
            ("--out empty", ["run", reference, "--out", ""]),
            ("two inputs", ["run", reference, reference] + out),
            ("--log without value", ["run", reference, "--log"]),
            ("/dev/zero as input", ["run", "/dev/zero"] + out),
            ("directory as input", ["run", "{dir}"] + out),
            ("missing input", ["run", "{dir}/none.toml"] + out),
            ("--resume of nothing", ["run", reference, "--resume", "--out", "{dir}/none.h5"]),
            ("ensemble 0 realizations", ["ensemble", poly, "--realizations", "0"] + out),
            ("ensemble x realizations", ["ensemble", poly, "--realizations", "x"] + out),
            ("ensemble no --out", ["ensemble", poly, "--realizations", "2"]),
            ("modes no --out", ["modes", poly, "--realizations", "2"]),
            ("relax no --out", ["relax", poly]),
            ("analyze nothing", ["analyze"]),
            ("analyze a TOML file", ["analyze", reference]),
            ("analyze a packing file", ["analyze", files["packing"]]),
            ("resume a packing file", ["run", reference, "--resume", "--out",
                                       files["packing"]]),
            ("packing.path a run file", ["run", reference, "--set", 'packing.type="file"',
                                         "--set", f'packing.path="{files["run"]}"'] + out)]:
        add(cli, name, argv)
    def fifo(work):
        os.mkfifo(os.path.join(work, "fifo"))
        return []
    add(cli, "FIFO as input", ["run", "{dir}/fifo"] + out, setup=fifo)

    outputs = "outputs: never overwrite an input or a result"
    for command in ("run", "relax", "lattice", "eigen"):
        inp = poly if command == "relax" else reference
        add(outputs, f"{command} --out its input", [command, "{dir}/in.toml", "--out",
                                                    "{dir}/in.toml"] + short,
            setup=lambda work, inp=inp: [_copy(inp, work, "in.toml")])
    add(outputs, "ensemble --out its input", ["ensemble", "{dir}/in.toml", "--realizations",
                                              "1", "--out", "{dir}/in.toml"] + short,
        setup=lambda work: [_copy(poly, work, "in.toml")])

    def linked(work, kind):
        path = _copy(reference, work, "in.toml")
        (os.symlink if kind == "symlink" else os.link)(path, os.path.join(work, "out.h5"))
        return [path]
    for kind in ("symlink", "hard link"):
        add(outputs, f"run --out a {kind} to its input",
            ["run", "{dir}/in.toml", "--out", "{dir}/out.h5"] + short,
            setup=lambda work, kind=kind: linked(work, kind))
    add(outputs, "run --out its packing file",
        ["run", reference, "--set", 'packing.type="file"', "--set",
         'packing.path="{dir}/pk.h5"', "--out", "{dir}/pk.h5"],
        setup=lambda work: [_copy(files["packing"], work, "pk.h5")])
    add(outputs, "refused rerun onto a complete result",
        ["run", reference, "--out", "{dir}/old.h5", "--set", "contact.kn=-1"],
        must_fail=False, setup=lambda work: [_copy(files["run"], work, "old.h5")])
    add(outputs, "blown-up rerun onto a complete result",
        ["run", reference, "--out", "{dir}/old.h5", "--set", "contact.gamma_n=30"] + short,
        must_fail=False, setup=lambda work: [_copy(files["run"], work, "old.h5")])

    blowup = "physics: unstable or impossible runs"
    for name, sets in [
            ("gamma_n = 30", ["contact.gamma_n=30"]), ("gamma_n = 1e3", ["contact.gamma_n=1e3"]),
            ("gamma_b = 1e3", ["background.gamma_b=1e3"]),
            ("source velocity 1e300", ["source.velocity=[0.0, 0.0, 1e300]"]),
            ("radius 1e300", ["packing.radius=1e300"]),
            ("allow_large_dt, dt = 1e-5", ["run.allow_large_dt=true", "run.dt=1e-5",
                                           "output.interval=1e-5", "run.duration=1e-3"]),
            ("1e3 m/s kick", ["source.velocity=[0.0, 0.0, 1e3]"]),
            ("3 mm layer shift", ['source.type="layer_shift"', "source.layer=0",
                                  "source.displacement=[0.0, 0.0, 3e-3]"])]:
        argv = ["run", reference] + out + short
        for s in sets:
            argv += ["--set", s]
        add(blowup, name, argv)
    add(blowup, "kn = 1e300 with automatic dt",
        ["run", "{dir}/in.toml", "--set", "contact.kn=1e300"] + out + short,
        setup=lambda work: [_write(work, "in.toml", _without_line(ref_text, "dt ="))])

    sizes = "resources: sizes and failing writes"
    for name, sets in [("layers = 1e9", ["packing.layers=1000000000"]),
                       ("nx = ny = 1e5", ["packing.nx=100000", "packing.ny=100000"]),
                       ("duration = 1e13 s", ["run.duration=1e13"])]:
        argv = ["run", reference] + out
        for s in sets:
            argv += ["--set", s]
        add(sizes, name, argv)
    for command, inp in (("run", reference), ("relax", poly)):
        add(sizes, f"{command} into a full disk (ulimit -f)",
            ["/bin/sh", "-c", "trap '' XFSZ; ulimit -f 64; exec \"$0\" \"$@\"", "{granwave}",
             command, inp, "--out", "{dir}/o.h5", "--set", "run.duration=2e-4"])

    petsc = "eigen: PETSc/SLEPc options"
    for method, options in [("all", ["-eps_tol", "banana"]), ("dos", ["-eps_tol", "banana"]),
                            ("all", ["-st_ksp_type", "nonsense"]), ("all", ["-eps_tool", "1"]),
                            ("all", ["-eps_nev", "-3"]), ("dos", ["-no_such_option"])]:
        add(petsc, f"{method} {' '.join(options)}",
            ["eigen", "{dir}/in.toml", "--out", "{dir}/e.h5"] + options,
            setup=lambda work, m=method: [_write(work, "in.toml", _periodic_bar(reference, m))])
    return cases


# ---- damaged files ---------------------------------------------------------------------

def _datasets(path):
    names = []
    with h5py.File(path, "r") as f:
        f.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
    return names


def _mutations(dtype, shape):
    """(name, function of the old array -> new array or None to delete)."""
    muts = [("deleted", None)]
    if len(shape) >= 1 and shape[0] > 1:
        muts.append(("one row short", lambda a: a[:-1]))
    if np.issubdtype(dtype, np.floating):
        for label, v in (("NaN", np.nan), ("Inf", np.inf), ("-1e300", -1e300)):
            muts.append((f"{label} in the first element", lambda a, v=v: _first(a, v)))
        muts.append(("stored as int32", lambda a: np.clip(np.nan_to_num(a), -2**31, 2**31 - 1).astype(np.int32)))
    elif np.issubdtype(dtype, np.integer):
        for label, v in (("-1", -1), ("1e9", 10**9)):
            muts.append((f"{label} in the first element", lambda a, v=v: _first(a, v)))
        muts.append(("all zero", lambda a: np.zeros_like(a)))
        muts.append(("stored as float", lambda a: a.astype(np.float64) + 0.5))
    return muts


def _first(a, v):
    b = np.array(a, copy=True)
    if b.size:
        b.flat[0] = v
    return b


def _damage(src, work, name, dataset, mutate, protect):
    path = _copy(src, work, name)
    with h5py.File(path, "r+") as f:
        old = f[dataset][()]
        del f[dataset]
        if mutate is not None:
            f.create_dataset(dataset, data=mutate(np.asarray(old)))
    return [path] if protect else []


def damaged_file_cases(reference, short, files):
    """Every dataset of a packing and a run file, each damaged several ways, given to the
    readers that load it. Damage in a dataset a reader does not need may be accepted; a
    crash or hang never is."""
    cases = []
    readers = {
        "packing": [["run", reference, "--set", 'packing.type="file"', "--set",
                     'packing.path="{dir}/f.h5"', "--out", "{dir}/o.h5",
                     "--set", "run.duration=2e-5"]],
        "run": [["analyze", "{dir}/f.h5", "--out", "{dir}/a.h5"],
                ["run", reference, "--resume", "--out", "{dir}/f.h5"] + short[:2] +
                ["--set", "run.duration=4e-5"] + short[4:]],
    }
    for kind, argvs in readers.items():
        src = files[kind]
        with h5py.File(src, "r") as f:
            shapes = {n: (f[n].dtype, f[n].shape) for n in _datasets(src)}
        for dataset, (dtype, shape) in shapes.items():
            for label, mutate in _mutations(dtype, shape):
                for argv in argvs:
                    cases.append(_case(
                        f"damaged {kind} files (values, shapes, types)",
                        f"{argv[0]} {'--resume ' if '--resume' in argv else ''}/{dataset} {label}",
                        argv, False,
                        lambda work, d=dataset, m=mutate, s=src, p="--resume" not in argv:
                        _damage(s, work, "f.h5", d, m, p)))
    return cases


def _flipped(src, work, seed, bits=16):
    import random
    data = bytearray(open(src, "rb").read())
    r = random.Random(seed)
    for _ in range(bits):
        data[r.randrange(len(data))] ^= 1 << r.randrange(8)
    path = os.path.join(work, "f.h5")
    with open(path, "wb") as f:
        f.write(data)
    return []


def byte_flip_cases(reference, short, files, seeds=100):
    """Raw corruption: 16 flipped bits anywhere in a run file, for analyze and --resume. A
    flip in bytes the reader does not look at may go unnoticed (the file has no checksums);
    a crash in granwave's code never may (one inside libhdf5 is reported upstream)."""
    cases = []
    for seed in range(seeds):
        for argv in (["analyze", "{dir}/f.h5", "--out", "{dir}/a.h5"],
                     ["run", reference, "--resume", "--out", "{dir}/f.h5"] + short[:2] +
                     ["--set", "run.duration=4e-5"] + short[4:]):
            cases.append(_case("raw byte flips in run files", f"{argv[0]} seed {seed}", argv,
                               False, lambda work, s=seed: _flipped(files["run"], work, s)))
    return cases
