#!/usr/bin/python3
"""Eigenmodes of a frozen packing against a transient run of the same packing, as numbers.

usage: /usr/bin/python3 scripts/eigen_compare.py EIGEN.h5 RUN.h5 --lattice LATTICE.h5
           [--reference EIGEN_REGULAR.h5] [--figures DIR] [--json]

EIGEN.h5 from `granwave eigen` (method "all"), RUN.h5 from `granwave run` of the same
packing (both loaded from one packing file, packing.path; periodic along z so that the
layer index is a wave number), LATTICE.h5 from `granwave lattice` along z (the Bloch
branches). docs/validation.md ("Eigenmodes against transient runs") defines every number:

- ridges: per mode number N_l (k = 2 pi N_l / L) the frequency of the largest projected
  amplitude, the same definition for the eigenmodes (R^2 of eqs. 5.17-5.18 per mode) and
  the run (|2D FFT|^2 of the layer means, +N_l and -N_l summed); P from the longitudinal
  projection / v_z, S from the transverse one / v_x; RMS differences over the N_l where
  both ridges of a pair are defined, in Hz and relative to the highest mode frequency.
- DOS against the power spectrum of the run (|FFT_t|^2 of v_z and v_x summed over layers)
  on the DOS bins: correlation of the normalised curves and the largest peaks; also
  against the DOS weighted by what layer means can see of each mode.
- localisation: the participation ratio of every mode (docs/theory.md) binned against
  frequency, the frequency above which it stays below a fraction of the regular bar's
  median, against the run's transmitted band (far/near amplitude ratio >= 0.1, the
  definition of scripts/poly_spectra.py).
Exit status: 0 compared, 2 a file that is not what it must be (message on stderr).
"""
import argparse
import importlib.util
import json
import os
import sys

import numpy as np

from eigen_compare_files import check_same_packing, read_eigen, read_lattice, read_run, refuse

MIN_SHARE = 0.01  # eigen ridge defined: the largest mode holds >= 1 % of the column's R^2
MIN_PEAK = 1e-3  # run ridge defined: column peak >= 1e-3 x the largest column peak ...
MIN_CONTRAST = 10.0  # ... and >= 10 x the column's median power
PAD = 8  # zero padding of the time axis for the ridge (peak of the continuous transform)
SMOOTH_HZ = 1000.0  # running mean of the single run's |F| before the far/near ratio
PR_FRACTION = 0.5  # localised: binned mean PR below this fraction of the reference median


def eigen_ridge(freq, amplitude):
    power = amplitude**2
    top = np.argmax(power, axis=0)
    share = power[top, np.arange(power.shape[1])] / np.maximum(power.sum(axis=0), 1e-300)
    return freq[top], share >= MIN_SHARE


def transient_image(time, signal, pad=PAD):
    """|FFT|^2 over (time, layer) of the layer means, windowed (Hann) and zero padded in
    time; +N_l and -N_l summed. Returns the frequencies and the image [f, N_l = 1..L/2]."""
    samples, layers = signal.shape
    data = (signal - signal.mean(axis=0)) * np.hanning(samples)[:, None]
    n = pad * samples
    spectrum = np.abs(np.fft.fft(np.fft.fft(data, axis=1), n=n, axis=0)[: n // 2 + 1]) ** 2
    half = layers // 2
    image = spectrum[:, 1:half + 1].copy()
    image[:, : layers - half - 1] += spectrum[:, layers - 1:half:-1]
    return np.fft.rfftfreq(pad * samples, time[1] - time[0]), image


def transient_ridge(freq, image, f_top, duration):
    keep = (freq <= f_top) & (freq >= 2.0 / duration)  # no mean drift, nothing above the modes
    f, im = freq[keep], image[keep]
    top = np.argmax(im, axis=0)
    peak = im[top, np.arange(im.shape[1])]
    defined = (peak >= MIN_PEAK * peak.max()) & (peak >= MIN_CONTRAST * np.median(im, axis=0))
    return f[top], defined


def ridge_rms(a, b, defined, f_max):
    if not np.any(defined):
        return {"rms_hz": float("nan"), "rms_over_fmax": float("nan"), "columns": 0}
    rms = float(np.sqrt(np.mean((a[defined] - b[defined]) ** 2)))
    return {"rms_hz": rms, "rms_over_fmax": rms / f_max, "columns": int(defined.sum())}


def largest_peaks(values, centres, count=3):
    inner = [j for j in range(len(values)) if values[j] > 0
             and values[j] > (values[j - 1] if j else -1)
             and values[j] >= (values[j + 1] if j + 1 < len(values) else -1)]
    return [float(centres[j]) for j in sorted(inner, key=lambda j: -values[j])[:count]]


def band_definition():
    """scripts/poly_spectra.py's transmitted band and default layers (the definitions of the
    polydisperse ensembles, reused)."""
    here = os.path.join(os.path.dirname(os.path.realpath(__file__)), "poly_spectra.py")
    spec = importlib.util.spec_from_file_location("poly_spectra", here)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.band_edge, module.derived_layers


def compare_ridges(e, r, lattice):
    f_max = float(e["frequency"].max())
    n_l = np.arange(1, e["longitudinal"].shape[1] + 1)
    k = 2 * np.pi * n_l / e["length"]
    duration = r["time"][-1] - r["time"][0]
    out, curves = {}, {}
    for branch, eigen_part, field in (("P", "longitudinal", "v_z"), ("S", "transverse", "v_x")):
        fe, de = eigen_ridge(e["frequency"], e[eigen_part])
        freq, image = transient_image(r["time"], r[field])
        if image.shape[1] != len(n_l):
            refuse(f"{r['path']}: {2 * image.shape[1]} layers, the eigen file {2 * len(n_l)}")
        ft, dt = transient_ridge(freq, image, 1.05 * f_max, duration)
        fb = np.interp(k, lattice["k"], lattice[branch])
        out[branch] = {"eigen_vs_transient": ridge_rms(fe, ft, de & dt, f_max),
                       "eigen_vs_bloch": ridge_rms(fe, fb, de, f_max),
                       "transient_vs_bloch": ridge_rms(ft, fb, dt, f_max)}
        curves[branch] = (n_l, fe, de, ft, dt, fb, freq, image)
    return out, curves


def compare_dos(e, r):
    edges, counts = e["edges"], e["counts"]
    centres = 0.5 * (edges[1:] + edges[:-1])
    samples = len(r["time"])
    window = np.hanning(samples)[:, None]
    # zero padded as the ridges, so that every DOS bin holds several frequency samples
    freq = np.fft.rfftfreq(PAD * samples, r["time"][1] - r["time"][0])
    power = sum((np.abs(np.fft.rfft((r[v] - r[v].mean(axis=0)) * window, n=PAD * samples,
                                    axis=0)) ** 2).sum(axis=1) for v in ("v_z", "v_x"))
    binned = np.histogram(freq, bins=edges, weights=power)[0]
    seen = (e["longitudinal"] ** 2).sum(axis=1) + (e["transverse"] ** 2).sum(axis=1)
    visible = np.histogram(e["frequency"], bins=edges, weights=seen)[0]
    norm = [c / c.sum() if c.sum() > 0 else c for c in (counts, visible, binned)]
    corr = lambda a, b: float(np.corrcoef(a, b)[0, 1])
    return {"correlation_power_dos": corr(norm[2], norm[0]),
            "correlation_power_visible_dos": corr(norm[2], norm[1]),
            "dos_peaks_hz": largest_peaks(counts, centres),
            "visible_dos_peaks_hz": largest_peaks(visible, centres),
            "power_peaks_hz": largest_peaks(binned, centres),
            "modes_seen_by_layer_means": int(np.sum(seen >= 1e-3 * seen.max())),
            # what layer means keep of the DOS's largest bin (the 35 kHz flat band: ~0)
            "visible_share_at_dos_peak": float(norm[1][np.argmax(counts)] / norm[0].max()),
            "n_modes": int(len(e["frequency"]))}, (centres, norm)


def localisation(e, reference, r, band_edge, derived_layers, ratio):
    edges = e["edges"]
    live = reference["frequency"] > 1e-3 * reference["frequency"].max()  # not the zero modes
    ref = float(np.median(reference["pr"][live]))
    sums = np.histogram(e["frequency"], bins=edges, weights=e["pr"])[0]
    mean = np.where(e["counts"] > 0, sums / np.maximum(e["counts"], 1), np.nan)
    localised = mean < PR_FRACTION * ref
    populated = np.nonzero(e["counts"] > 0)[0]
    f_loc = float("nan")
    for j in populated:
        if np.all(localised[populated[populated >= j]]):
            f_loc = float(edges[j])
            break
    layers = r["v_z"].shape[1]
    near, far = derived_layers(layers)
    dt = r["time"][1] - r["time"][0]
    spectrum = dt * np.abs(np.fft.rfft(r["v_z"], axis=0))  # as the ensemble's |F(f, z)|
    freq = np.fft.rfftfreq(len(r["time"]), dt)
    # Up to just above the highest mode: beyond it both layers hold the same noise floor,
    # which would count as transmitted (a band reaching 1.05 f_max means "everything").
    inside = freq <= 1.05 * e["frequency"].max()
    spectrum, freq = spectrum[inside], freq[inside]
    raw = float(band_edge(freq, spectrum[:, near], spectrum[:, far], ratio))
    # One run, not an ensemble: the average over packings that smooths the far/near ratio
    # is replaced by a running mean of |F| over +-SMOOTH_HZ (single frequencies where the
    # far layer sits near a node of the ring would otherwise end the band).
    half = max(int(round(SMOOTH_HZ / freq[1])), 0)
    kernel = np.ones(2 * half + 1) / (2 * half + 1)
    near_s, far_s = (np.convolve(spectrum[:, j], kernel, mode="same") for j in (near, far))
    edge = float(band_edge(freq, near_s, far_s, ratio))
    above = e["frequency"] > edge
    return {"reference_median_pr": ref, "fraction": PR_FRACTION,
            "localisation_frequency_hz": f_loc, "transmitted_band_hz": edge,
            "transmitted_band_unsmoothed_hz": raw, "smoothing_hz": SMOOTH_HZ,
            "near_layer": int(near), "far_layer": int(far), "ratio": ratio,
            "median_pr_below_band": float(np.median(e["pr"][~above & (e["frequency"] > 0)])),
            "median_pr_above_band": float(np.median(e["pr"][above])) if above.any() else None,
            "share_localised_above_band": float(np.mean(e["pr"][above] < PR_FRACTION * ref))
            if above.any() else None}, (mean, freq, spectrum[:, far] / spectrum[:, near])


def finite_or_null(value):
    """JSON has no NaN: an undefined number (no localisation, no common N_l) is null."""
    if isinstance(value, dict):
        return {k: finite_or_null(v) for k, v in value.items()}
    if isinstance(value, list):
        return [finite_or_null(v) for v in value]
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def print_report(e, r, ridges, dos, loc):
    print(f"{e['path']} against {r['path']} ({len(e['frequency'])} modes, "
          f"f_max {e['frequency'].max():.1f} Hz)")
    for branch, pairs in ridges.items():
        for name, v in pairs.items():
            print(f"  {branch} ridge, {name.replace('_', ' ')}: RMS {v['rms_hz']:.1f} Hz = "
                  f"{100 * v['rms_over_fmax']:.3f} % of f_max over {v['columns']} N_l")
    print(f"  DOS vs transient power: correlation {dos['correlation_power_dos']:.3f}; "
          f"visible DOS vs power: {dos['correlation_power_visible_dos']:.3f}; layer means see "
          f"{dos['modes_seen_by_layer_means']} of {dos['n_modes']} modes, "
          f"{dos['visible_share_at_dos_peak']:.3f} of the largest DOS bin")
    for name in ("dos_peaks_hz", "visible_dos_peaks_hz", "power_peaks_hz"):
        print(f"    {name}: {', '.join(f'{p:.0f}' for p in dos[name])}")
    f_loc = loc["localisation_frequency_hz"]
    print(f"  localisation (binned mean PR < {loc['fraction']} x reference median "
          f"{loc['reference_median_pr']:.3f}) above "
          f"{'none' if np.isnan(f_loc) else f'{f_loc:.0f} Hz'}; transmitted band (far layer "
          f"{loc['far_layer']} / near {loc['near_layer']} >= {loc['ratio']}) up to "
          f"{loc['transmitted_band_hz']:.0f} Hz (|F| averaged over +-{loc['smoothing_hz']:.0f} Hz; "
          f"unsmoothed {loc['transmitted_band_unsmoothed_hz']:.0f} Hz)")
    print(f"    median PR below the band {loc['median_pr_below_band']:.3f}, above "
          f"{loc['median_pr_above_band']}, share localised above {loc['share_localised_above_band']}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("eigen")
    ap.add_argument("run")
    ap.add_argument("--lattice", required=True, help="granwave lattice file along z")
    ap.add_argument("--reference", help="eigen file of the regular bar (default EIGEN.h5)")
    ap.add_argument("--ratio", type=float, default=0.1, help="far/near transmitted (0.1)")
    ap.add_argument("--figures", help="directory for the PNG figures")
    ap.add_argument("--json", action="store_true", help="print the numbers as one JSON object")
    a = ap.parse_args(argv)
    e, r, lattice = read_eigen(a.eigen), read_run(a.run), read_lattice(a.lattice)
    reference = read_eigen(a.reference) if a.reference else e
    check_same_packing(e, r)
    band_edge, derived_layers = band_definition()
    ridges, curves = compare_ridges(e, r, lattice)
    dos, dos_curves = compare_dos(e, r)
    loc, loc_curves = localisation(e, reference, r, band_edge, derived_layers, a.ratio)
    if a.json:
        print(json.dumps(finite_or_null({"eigen": e["path"], "run": r["path"], "ridges": ridges,
                                         "dos": dos, "localisation": loc})))
    else:
        print_report(e, r, ridges, dos, loc)
    if a.figures:
        from eigen_compare_figures import write_figures

        for path in write_figures(a.figures, e, curves, dos_curves, loc, loc_curves):
            print(f"eigen_compare: wrote {path}", file=sys.stderr if a.json else sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
