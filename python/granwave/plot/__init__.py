"""granwave-plot: figures of any granwave file, built on granwave.open.

Every kind either gets its figures or a plain message (exit status 2) saying what the
tool can do with it; errors in the input end with a message, not a traceback.
"""
import argparse
import os
import sys

from .. import kind_of, open as open_file, open_analysis

USAGE = """Figures of a granwave file: granwave-plot FILE.h5 --out DIR [options]

By the file's kind (root attribute `kind`, or its layout for older files):
  run        signals_<field>.png (the field at --layers), spacetime_<field>.png (over
             time and layer position z), energy.png; with an analysis (--analysis A.h5,
             else RUN.analysis.h5 beside the run, else an /analysis group in the run file)
             also dispersion_, frequency_space_, srt_ and speed_distance_<field>.png
  analysis   the analysis figures alone (panel a) of the SRT figure needs the run: use
             granwave-plot RUN.h5 --analysis A.h5)
  ensemble   ensemble_signals_, ensemble_frequency_space_, ensemble_dispersion_<field>.png
             (also for one realization file of FILE.h5.parts/)
  modes      modes_set_SS_<field>.png per mode set (also for one realization file)
  lattice    lattice_branches.png
  eigen      dos.png, dos_counts.png, eigen_dispersion.png (--compare E2.h5, --transient RUN.h5)
  packing    packing.png (radius histogram, particles and mean radius per layer)
  master equation  master_equation.png

granwave-plot --damping-study RUN.h5... --out DIR [--layers 11,46,81,116,151] plots the
first-peak amplitude against contact.gamma_n over analysed runs (damping_study.png).
Uses Debian's python3-h5py, python3-xarray and python3-matplotlib (hence /usr/bin/python3).
Exit status: 0 figures written, 2 bad usage or a file the tool cannot plot."""


def _parser():
    p = argparse.ArgumentParser(prog="granwave-plot", description=USAGE,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("files", nargs="+", metavar="FILE.h5")
    p.add_argument("--out", required=True, help="directory for the PNG files")
    p.add_argument("--layers", default=None,
                   help="comma-separated layer indices (default: at 5, 40 and 75 %% of the bar; "
                        "11,46,81,116,151 for --damping-study)")
    p.add_argument("--field", default=None, help="per-layer field (default: from the source) or mode field")
    p.add_argument("--analysis", default=None, help="run file: its analysis file (default RUN.analysis.h5)")
    p.add_argument("--compare", default=None, help="eigen file: a second eigen file for the DOS")
    p.add_argument("--transient", default=None, help="eigen file: a run file of the same packing")
    p.add_argument("--damping-study", action="store_true",
                   help="one figure over several analysed run files that differ in contact.gamma_n")
    return p


def _plot_run(path, args, written):
    from ._analysis import plot_analysis
    from ._run import plot_run

    ds = open_file(path)
    if int(ds.attrs.get("complete", 0)) != 1:
        print(f"granwave-plot: warning: {path} is incomplete (run did not finish)", file=sys.stderr)
    plot_run(ds, args, written)
    # An analysis file may hold several fields: --field picks one, else the first.
    analysis = open_analysis(path, args.analysis, field=args.field)
    if analysis is None:
        print(f"granwave-plot: {path} has no analysis; run `granwave analyze {path}` "
              "for the dispersion, spectral-ratio and speed figures", file=sys.stderr)
    else:
        plot_analysis(analysis, ds, args.out, written)


def _plot(path, kind, args, written):
    from . import _others

    if kind == "granwave_run":
        return _plot_run(path, args, written)
    if kind == "granwave_eigen":
        from . import _eigen

        args.file = path
        return _eigen.main(args)
    if kind == "granwave_analysis":
        from ._analysis import plot_analysis

        return plot_analysis(open_file(path, field=args.field), None, args.out, written)
    plotters = {
        "granwave_ensemble": _others.plot_ensemble,
        "granwave_realization": _others.plot_ensemble,
        "granwave_modes": _others.plot_modes,
        "granwave_mode_realization": _others.plot_modes,
        "granwave_lattice": _others.plot_lattice,
        "granwave_packing": _others.plot_packing,
        "granwave_master_equation": _others.plot_master_equation,
    }
    return plotters[kind](open_file(path), args, written)


def main(argv=None):
    args = _parser().parse_args(argv)
    try:
        if args.damping_study:
            from ._damping import plot_damping_study

            layers = [int(x) for x in (args.layers or "11,46,81,116,151").split(",") if x.strip()]
            return plot_damping_study(args.files, layers, args.out)
        if len(args.files) != 1:
            _parser().error("one FILE.h5 (several only with --damping-study)")
        path = args.files[0]
        if not os.path.exists(path):
            raise ValueError(f"{path}: no such file")
        kind = kind_of(path)
        os.makedirs(args.out, exist_ok=True)
        written = []
        status = _plot(path, kind, args, written)
    except KeyError as error:  # an item this layout should have
        print(f"granwave-plot: {' '.join(args.files)}: missing {error} (a damaged file or "
              "one of another layout)", file=sys.stderr)
        return 2
    except (ValueError, OSError) as error:
        print(f"granwave-plot: {error}", file=sys.stderr)
        return 2
    for p in written:
        print(f"granwave-plot: wrote {p}")
    return status or 0
