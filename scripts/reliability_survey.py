#!/usr/bin/python3
"""Tries granwave on hostile input the way a careless user, a full disk or a broken file
would, and prints the reliability table of docs/user-guide.md.

    scripts/reliability_survey.py build/bin/granwave [--details survey.txt] [--quick]

Every case runs in its own scratch directory. A case is counted as
- refused:  exit 2 (input, usage or file error) with a "granwave:" message;
- stopped:  exit 1 (runtime failure: a run that blew up, a write that failed);
- accepted: exit 0 (only allowed where the category says the input may be valid);
- crash:    any other exit, a signal, or no "granwave:" message on a failure;
- hang:     still running after the time limit.
"Complete files from bad input" counts files with complete = 1 left by a case whose input
must be refused or stopped; "data lost" counts inputs or earlier results whose bytes
changed. Uses Debian's /usr/bin/python3 (h5py, numpy).
"""
import argparse
import collections
import hashlib
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import tomllib

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reliability_cases import byte_flip_cases, damaged_file_cases, fixed_cases  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REFERENCE = os.path.join(ROOT, "inputs", "fcc_p_wave.toml")
SHORT = ["--set", "packing.layers=24", "--set", "run.duration=2e-5",
         "--set", "output.interval=2e-6"]
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
Case = collections.namedtuple("Case", "category name argv must_fail setup", defaults=[None])


def sha(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def claims_complete(path):
    try:
        with h5py.File(path, "r") as f:
            return int(f.attrs.get("complete", 0)) == 1
    except Exception:
        return False


def run_case(binary, case, scratch, limit):
    """Runs one case; returns (outcome, detail, complete_from_bad, lost)."""
    work = tempfile.mkdtemp(dir=scratch)
    protected = case.setup(work) if case.setup else []
    before = {p: sha(p) for p in protected if os.path.isfile(p)}
    argv = [a.replace("{dir}", work) for a in case.argv]
    argv = [binary if a == "{granwave}" else a for a in argv]
    if argv[0] != binary and not argv[0].startswith("/"):
        argv = [binary] + argv
    try:
        p = subprocess.run(argv, cwd=work, env=ENV, capture_output=True, text=True,
                           timeout=limit, errors="replace", start_new_session=True)
        code, err = p.returncode, p.stderr
    except subprocess.TimeoutExpired as e:
        code, err = None, (e.stderr or b"").decode(errors="replace")
    said = "granwave" in err
    if code is None:
        outcome = "hang"
    elif code == 2 and said:
        outcome = "refused"
    elif code == 1 and said:
        outcome = "stopped"
    elif code == 0:
        outcome = "accepted"
    else:
        outcome = "crash"
    complete = 0
    if case.must_fail:
        for dirpath, _, names in os.walk(work):
            for n in names:
                path = os.path.join(dirpath, n)
                if n.endswith(".h5") and path not in before and claims_complete(path):
                    complete += 1
    lost = sum(1 for p, h in before.items() if not os.path.isfile(p) or sha(p) != h)
    last = [line for line in err.splitlines() if line.strip()]
    detail = f"exit {code}: {last[-1][:200] if last else '(no message)'}"
    shutil.rmtree(work, ignore_errors=True)
    return outcome, detail, complete, lost


def numeric_value_cases(stored_input):
    """Hostile values for every key of the effective input: the wrong type, non-finite and
    out-of-range numbers. Wrong types and non-finite numbers must be refused; huge ones may
    also stop at run time or (for a key that allows them) run."""
    cases = []
    for table, entries in stored_input.items():
        if not isinstance(entries, dict):
            continue
        for key, value in entries.items():
            if isinstance(value, dict) or table in ("output",) and key == "file":
                continue
            dotted = f"{table}.{key}"
            wrong_type = ['"banana"', "{a = 1}"] if not isinstance(value, str) else ["1.5", "[1]"]
            values = list(wrong_type)
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                values += ["nan", "inf", "-inf"]
            for v in values:
                cases.append(Case("input values: wrong type or non-finite", f"{dotted}={v}",
                                  ["run", REFERENCE, "--out", "{dir}/o.h5"] + SHORT +
                                  ["--set", f"{dotted}={v}"], True))
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                for v in ["1e300", "-1e300", "-1"]:
                    cases.append(Case("input values: out of range (may be valid)",
                                      f"{dotted}={v}",
                                      ["run", REFERENCE, "--out", "{dir}/o.h5"] + SHORT +
                                      ["--set", f"{dotted}={v}"], False))
    return cases


def syntax_cases():
    """The reference file with each key line duplicated or followed by a stray line: TOML
    forbids both, so every one must be refused naming the line."""
    lines = open(REFERENCE).read().splitlines()
    cases = []
    for i, line in enumerate(lines):
        if "=" not in line or line.lstrip().startswith("#"):
            continue
        for how, extra in (("duplicated", line), ("stray", "= 3"), ("unknown key", "kx = 1")):
            text = "\n".join(lines[: i + 1] + [extra] + lines[i + 1:]) + "\n"

            def setup(work, text=text):
                path = os.path.join(work, "in.toml")
                with open(path, "w") as f:
                    f.write(text)
                return [path]
            cases.append(Case("input files: syntax, duplicates, unknown keys",
                              f"line {i + 1} {how}", ["run", "{dir}/in.toml", "--out",
                                                      "{dir}/o.h5"] + SHORT, True, setup))
    return cases


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binary")
    parser.add_argument("--details", help="write every case and its outcome here")
    parser.add_argument("--quick", action="store_true", help="every 5th value case only")
    parser.add_argument("--limit", type=float, default=120.0, help="seconds before a hang")
    args = parser.parse_args()
    binary = os.path.abspath(args.binary)
    scratch = tempfile.mkdtemp(prefix="granwave-survey-")
    try:
        seeds = os.path.join(scratch, "seeds")
        os.mkdir(seeds)
        files = make_seed_files(binary, seeds)
        with h5py.File(files["run"], "r") as f:
            stored = tomllib.loads(f.attrs["input"])
        cases = numeric_value_cases(stored)
        if args.quick:
            cases = cases[::5]
        cases += syntax_cases() + fixed_cases(REFERENCE, SHORT, files)
        cases += damaged_file_cases(REFERENCE, SHORT, files)
        cases += byte_flip_cases(REFERENCE, SHORT, files)
        tally = collections.defaultdict(collections.Counter)
        report = []
        for case in cases:
            outcome, detail, complete, lost = run_case(binary, case, scratch, args.limit)
            t = tally[case.category]
            t["tried"] += 1
            t[outcome] += 1
            t["complete from bad input"] += complete
            t["data lost"] += lost
            bad = outcome in ("crash", "hang") or complete or lost or (
                case.must_fail and outcome == "accepted")
            report.append(f"{'PROBLEM ' if bad else ''}{case.category} | {case.name} | "
                          f"{outcome} | {detail}")
        print_table(tally)
        if args.details:
            with open(args.details, "w") as f:
                f.write("\n".join(report) + "\n")
        problems = [r for r in report if r.startswith("PROBLEM")]
        for r in problems:
            print(r)
        return 1 if problems else 0
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def make_seed_files(binary, seeds):
    """A packing file and a run file with a checkpoint and snapshots, made by granwave."""
    packing = os.path.join(seeds, "packing.h5")
    run = os.path.join(seeds, "run.h5")
    poly = os.path.join(ROOT, "inputs", "poly_p_wave_da2.toml")
    steps = [[binary, "relax", poly, "--out", packing, "--set", "packing.layers=24"],
             [binary, "run", REFERENCE, "--out", run] + SHORT +
             ["--set", "output.checkpoint_every=4", "--set", "output.snapshot_every=5"]]
    for argv in steps:
        subprocess.run(argv, env=ENV, check=True, capture_output=True, cwd=seeds)
    return {"packing": packing, "run": run, "poly": poly}


def print_table(tally):
    columns = ["tried", "refused", "stopped", "accepted", "crash", "hang",
               "complete from bad input", "data lost"]
    print("| category | " + " | ".join(columns) + " |")
    print("|---|" + "---|" * len(columns))
    total = collections.Counter()
    for category in sorted(tally):
        total.update(tally[category])
        print(f"| {category} | " + " | ".join(str(tally[category][c]) for c in columns) + " |")
    print("| **all** | " + " | ".join(f"**{total[c]}**" for c in columns) + " |")


if __name__ == "__main__":
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    sys.exit(main())
