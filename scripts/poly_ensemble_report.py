#!/usr/bin/python3
"""Summarises a `granwave ensemble` file (docs/validation.md, "Weak polydispersity").

Prints the per-realization summaries (coordination number, first-lobe speed, clapping)
with mean and spread; on the averaged frequency-space diagram |F(f, z)| the transmitted
band (far/near >= --ratio) and its knee, and how deep frequencies reach; on the averaged
dispersion image |F(f, k)| the low-frequency speed and the band gaps by the cut-off method
(scripts/poly_spectra.py defines each). The same measures on each realization's own images
(FILE.h5.parts/) give their spread. With --figures DIR, writes the frequency-space diagram,
the dispersion image with the cut-off dots and the transmission curve (thesis Figs.
5.3-5.8); with --json, prints every number as one JSON object (for scripts/poly_tables.py).

An ensemble still running or stopped (no FILE.h5 yet) is read from the realizations done
in FILE.h5.parts/ (their mean).

usage: /usr/bin/python3 scripts/poly_ensemble_report.py FILE.h5 [--near L1] [--far L2]
           [--ratio R] [--fit LO HI] [--k-min K] [--figures DIR [--prefix P]] [--json]
Without --near/--far the two layers come from the bar's length L as `granwave analyze`
derives its layer ranges (docs/input-reference.md): near = round(L/20), far = round(3L/10),
so 10 and 60 on the 200-layer bar.
"""
import argparse
import glob
import json
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import poly_spectra as ps  # noqa: E402

MINIMUM_LAYERS = 8  # as granwave analyze (kMinimumAnalysisLayers)
CLAPPING_TIMES = (0.1e-3, 0.5e-3, 1.0e-3, 1.5e-3)  # s
PROBE_FREQUENCIES = (2e3, 5e3, 8e3, 12e3, 20e3, 30e3, 35e3, 47e3)


def refuse(message):
    """Bad input: the message on stderr, exit status 2 (as granwave's own tools)."""
    print(message, file=sys.stderr)
    sys.exit(2)


def kind(f):
    k = f.attrs.get("kind", "")
    return k.decode() if isinstance(k, bytes) else str(k)


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("file")
    parser.add_argument("--near", type=int, default=None,
                        help="near layer (default round(L/20) of the bar's L layers: 10 of 200)")
    parser.add_argument("--far", type=int, default=None,
                        help="far layer (default round(3L/10): 60 of 200)")
    parser.add_argument("--ratio", type=float, default=0.1,
                        help="far/near amplitude ratio that counts as transmitted (0.1)")
    parser.add_argument("--factor", type=float, default=6.0,
                        help="cut-off as a multiple of the mean coefficient (6, thesis 5.1.3)")
    parser.add_argument("--fit", type=float, nargs=2, default=[2e3, 8e3], metavar=("LO", "HI"),
                        help="frequency range [Hz] of the cut-off ridge slope (2e3 8e3)")
    parser.add_argument("--cut-fmax", type=float, default=100e3,
                        help="frequencies up to this [Hz] enter the cut-off's mean (100e3, "
                        "twice the bar's highest; 'inf' for the whole image)")
    parser.add_argument("--k-min", type=float, default=0.0,
                        help="only wave numbers above this [rad/m] enter the cut-off (0)")
    parser.add_argument("--knee-from", type=float, default=1e3,
                        help="lowest frequency [Hz] of the knee fit (1e3)")
    parser.add_argument("--gap-check", type=float, nargs=2, default=[18e3, 21e3],
                        metavar=("LO", "HI"), help="count realizations with a gap here")
    parser.add_argument("--figures", help="directory for PNG figures")
    parser.add_argument("--prefix", default="", help="file name prefix of the figures")
    parser.add_argument("--label", default=None, help="name in the JSON output and titles")
    parser.add_argument("--json", action="store_true", help="print one JSON object only")
    return parser.parse_args()


def read_ensemble(path):
    with h5py.File(path, "r") as f:
        if kind(f) != "granwave_ensemble":
            refuse(f"poly_ensemble_report: {path} is not an ensemble file (kind "
                   f"{kind(f) or 'none'}); it reads the files of `granwave ensemble --out` "
                   f"(granwave_ensemble)")
        e = f["ensemble"]
        r = e["realizations"]
        return {
            "field": f.attrs["field"].decode() if isinstance(f.attrs["field"], bytes)
            else str(f.attrs["field"]),
            "columns": {name: r[name][:] for name in r},
            "freq": e["frequency"][:], "k": e["wavenumber"][:],
            "spec": e["spectrum_mean"][:], "spec_err": e["spectrum_stderr"][:],
            "disp": e["dispersion_mean"][:],
            "time": e["time"][:], "clapping": e["clapping_mean"][:],
        }


def read_parts(path):
    """The same as read_ensemble from the realization files of an ensemble still running or
    stopped (PATH.parts/realization_*.h5): the mean over the realizations done so far, with
    frequencies and wave numbers as docs/file-format.md defines them for the ensemble file."""
    parts = sorted(glob.glob(path + ".parts/realization_*.h5"))
    if not parts:
        refuse(f"poly_ensemble_report: neither {path} nor realization files in {path}.parts/")
    spec, disp, claps, columns = [], [], [], {n: [] for n in ("coordination_number", "relax_steps",
                                                   "speed", "clapping", "seed")}
    for part in parts:
        with h5py.File(part, "r") as f:
            spec.append(f["spectrum"][:])
            disp.append(f["dispersion"][:])
            samples, layers = f["signal"].shape
            dt, dz = float(f.attrs["interval"]), float(f.attrs["layer_spacing"])
            field = f.attrs["field"]
            relax = f["relax"].attrs
            columns["coordination_number"].append(float(relax["coordination_number"]))
            columns["relax_steps"].append(float(relax["steps"]))
            columns["speed"].append(float(f.attrs["speed"]))
            columns["clapping"].append(float(f.attrs["final_clapping"]))
            columns["seed"].append(float(f.attrs["seed"]))
            time = f["time"][:]
            claps.append(f["clapping"][:])
    spec, disp = np.asarray(spec), np.asarray(disp)
    return {
        "field": field.decode() if isinstance(field, bytes) else str(field),
        "columns": {n: np.asarray(v) for n, v in columns.items()},
        "freq": np.arange(spec.shape[1]) / (samples * dt),
        "k": 2 * np.pi * (np.arange(layers) - layers // 2) / (layers * dz),
        "spec": spec.mean(axis=0), "spec_err": spec.std(axis=0, ddof=1) / np.sqrt(len(spec))
        if len(spec) > 1 else np.zeros_like(spec[0]),
        "disp": disp.mean(axis=0), "time": time, "clapping": np.mean(claps, axis=0),
    }


def realization_measures(path, freq, k, near, far, settings):
    """poly_spectra.measure on each realization file of PATH.parts/ (none if removed)."""
    results = []
    for part in sorted(glob.glob(path + ".parts/realization_*.h5")):
        with h5py.File(part, "r") as f:
            results.append(ps.measure(freq, k, f["spectrum"][:], f["dispersion"][:], near,
                                      far, settings))
    return results


def spread(values):
    x = np.asarray([v for v in values if np.isfinite(v)])
    if len(x) == 0:
        return {"mean": float("nan"), "std": float("nan"), "n": 0}
    return {"mean": float(x.mean()), "std": float(x.std(ddof=1)) if len(x) > 1 else 0.0,
            "min": float(x.min()), "max": float(x.max()), "n": int(len(x))}


def choose_layers(args, layers):
    if layers < MINIMUM_LAYERS:
        refuse(f"poly_ensemble_report: {args.file}: the bar has {layers} layers, too short "
               f"for --near/--far (at least {MINIMUM_LAYERS} needed)")
    near_default, far_default = ps.derived_layers(layers)
    near = near_default if args.near is None else args.near
    far = far_default if args.far is None else args.far
    for name, layer in (("--near", near), ("--far", far)):
        if not 0 <= layer < layers:
            refuse(f"poly_ensemble_report: {name} {layer} is outside the bar's {layers} "
                   f"layers (0 .. {layers - 1})")
    if near >= far:
        refuse(f"poly_ensemble_report: --near {near} must come before --far {far}")
    return near, far


def summarise(args):
    d = read_ensemble(args.file) if os.path.exists(args.file) else read_parts(args.file)
    freq, k, spec, disp = d["freq"], d["k"], d["spec"], d["disp"]
    near, far = choose_layers(args, spec.shape[1])
    settings = {"ratio": args.ratio, "factor": args.factor, "k_min": args.k_min,
                "cut_fmax": args.cut_fmax,
                "fit": tuple(args.fit), "gap_range": (1e3, freq.max()),
                "knee_from": args.knee_from}
    ens = ps.measure(freq, k, spec, disp, near, far, settings)
    each = realization_measures(args.file, freq, k, near, far, settings)
    lo, hi = args.gap_check
    with_gap = sum(any(g[0] <= hi and g[1] >= lo for g in m["gaps"]) for m in each)
    depth = ps.penetration(spec, near, args.ratio)
    probes = []
    for target in PROBE_FREQUENCIES:
        j = int(np.argmin(np.abs(freq - target)))
        probes.append({"f": float(freq[j]), "ratio": float(spec[j, far] / spec[j, near]),
                       "stderr": float(d["spec_err"][j, far] / spec[j, near]),
                       "depth": int(depth[j])})
    beyond = np.nonzero((freq > ens["band_edge"]) & (freq <= args.cut_fmax))[0]
    deepest = int(beyond[np.argmax(depth[beyond])]) if len(beyond) else None
    ridge, points = ps.ridge_speed(freq, k, disp, ens["band_edge"])
    # the top of the spectrum near the source: |F| at the near layer above 0.1 of its peak
    # (the threshold of the band; 1 % gives 72 and 57 kHz for linear P and S)
    strong = np.nonzero(spec[:, near] >= args.ratio * spec[:, near].max())[0]
    c = d["columns"]
    out = {
        "label": args.label or os.path.basename(args.file), "file": args.file,
        "field": d["field"], "realizations": int(len(c["coordination_number"])),
        "near": near, "far": far, "ratio": args.ratio, "fit": list(args.fit),
        "k_min": args.k_min, "factor": args.factor, "cut_fmax": args.cut_fmax,
        "coordination": spread(c["coordination_number"]),
        "relax_steps": spread(c["relax_steps"]),
        "first_lobe_speed": spread(c["speed"]), "clapping": spread(c["clapping"]),
        "band_edge": ens["band_edge"], "knee": ens["knee"], "knee_slopes": ens["knee_slopes"],
        "cutoff_speed": ens["cutoff_speed"], "cutoff_frequencies": ens["cutoff_frequencies"],
        "cutoff_speed_whole_image": ens["cutoff_speed_whole_image"],
        "gaps": ens["gaps"], "peak_ridge_speed": ridge, "peak_ridge_points": points,
        "per_realization": {name: spread([m[name] for m in each])
                            for name in ("band_edge", "knee", "cutoff_speed",
                                         "cutoff_speed_whole_image")},
        "gap_check": {"range": [lo, hi], "realizations_with_gap": int(with_gap),
                      "of": len(each)},
        "clapping_at": [[float(d["time"][j]), float(d["clapping"][j])] for j in
                        (int(np.argmin(np.abs(d["time"] - t))) for t in CLAPPING_TIMES)],
        "probes": probes, "spectrum_top": float(freq[strong[-1]]),
        "deepest_above_band": {"f": float(freq[deepest]) if deepest is not None else None,
                               "depth": int(depth[deepest]) if deepest is not None else None},
    }
    return out, d, ens


def print_summary(o):
    def line(name, s, unit=""):
        print(f"  {name}: mean {s['mean']:.4g}{unit}, std {s['std']:.3g}, n {s['n']}"
              + (f", range {s['min']:.4g} .. {s['max']:.4g}" if s["n"] else ""))

    print(f"{o['file']}: {o['realizations']} realizations, field {o['field']}")
    line("coordination number", o["coordination"])
    line("first-lobe speed", o["first_lobe_speed"], " m/s")
    line("clapping events (openings and closings) by the end", o["clapping"])
    print("  mean clapping events by t = " + ", ".join(f"{t * 1e3:.1f} ms: {c:.1f}"
                                                    for t, c in o["clapping_at"]))
    print(f"  transmitted band (|F| at layer {o['far']} >= {o['ratio']} x layer {o['near']}): "
          f"up to {o['band_edge'] / 1e3:.2f} kHz; knee {o['knee'] / 1e3:.2f} kHz")
    for p in o["probes"]:
        print(f"    f = {p['f'] / 1e3:5.1f} kHz: far/near = {p['ratio']:.3f} "
              f"(+- {p['stderr']:.3f}), below {o['ratio']} of layer {o['near']} "
              f"from layer {p['depth']}")
    print(f"  spectrum at layer {o['near']} above {o['ratio']} of its peak up to "
          f"{o['spectrum_top'] / 1e3:.1f} kHz")
    deep = o["deepest_above_band"]
    if deep["f"] is not None:
        print(f"  deepest above the band: {deep['f'] / 1e3:.1f} kHz, below {o['ratio']} of "
              f"layer {o['near']} from layer {deep['depth']}")
    print(f"  low-frequency speed, cut-off ({o['factor']:g} x mean up to "
          f"{o['cut_fmax'] / 1e3:g} kHz, k > {o['k_min']:g}) weighted ridge over "
          f"{o['fit'][0] / 1e3:g}-{o['fit'][1] / 1e3:g} kHz: {o['cutoff_speed']:.4g} m/s "
          f"({o['cutoff_frequencies']} frequencies); cut-off from the whole image "
          f"{o['cutoff_speed_whole_image']:.4g} m/s")
    gaps = ", ".join(f"{a / 1e3:.1f}-{b / 1e3:.1f}" if b > a else f"{a / 1e3:.1f}"
                     for a, b in o["gaps"] if a <= 40e3)
    print(f"  band gaps (no coefficient above the cut-off) below 40 kHz: {gaps or 'none'} kHz")
    g = o["gap_check"]
    print(f"  realizations with a gap in {g['range'][0] / 1e3:g}-{g['range'][1] / 1e3:g} kHz: "
          f"{g['realizations_with_gap']} of {g['of']}")
    for name, s in o["per_realization"].items():
        line(f"per realization, {name}", s)
    print(f"  low-frequency speed from the dispersion peak ridge below the band edge: "
          f"{o['peak_ridge_speed']:.4g} m/s ({o['peak_ridge_points']} wave numbers)")


def main():
    args = parse_args()
    out, data, ens = summarise(args)
    if args.figures:
        import poly_figures

        title = f"{out['label']}, {out['realizations']} realizations"
        out["figures"] = poly_figures.write(args.figures, args.prefix, title, data, ens,
                                            out["near"], out["far"], args.ratio)
    if args.json:
        print(json.dumps(out))
    else:
        print_summary(out)
        if args.figures:
            print(f"  figures: {', '.join(out['figures'])}")


if __name__ == "__main__":
    main()
