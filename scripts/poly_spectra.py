"""Measures on the frequency-space diagram |F(f, z)| and the dispersion image |F(f, k)| of
a polydisperse bar (docs/validation.md, "Weak polydispersity"): the transmitted band at a
far/near threshold and at the knee, the low-frequency speed and the band gaps by the
thesis's cut-off method, and how deep each frequency reaches. Pure functions on arrays,
shared by poly_ensemble_report.py and tests/python/test_poly_spectra.py.
"""
import numpy as np


def derived_layers(layers):
    """The default near and far layers of a bar of `layers` layers, as `granwave analyze`
    derives them (round(L/20), round(3L/10); at least 3 apart, never the source layer 1)."""
    near = max(round(layers / 20), 2)
    return near, max(round(3 * layers / 10), near + 2)


def band_edge(freq, near, far, ratio):
    """End of the low-frequency transmitted band: the last frequency of the first contiguous
    run (from the lowest f > 0 that transmits) where far >= ratio x near."""
    transmitted = far >= ratio * near
    above = np.nonzero(transmitted & (freq > 0))[0]
    if len(above) == 0:
        return 0.0
    edge = above[0]
    while edge + 1 < len(freq) and transmitted[edge + 1]:
        edge += 1
    return float(freq[edge])


def knee(freq, near, far, f_lo, f_hi):
    """The knee of the transmission curve: the break point f_k of the continuous
    two-segment least-squares fit  log10(far/near) = a + b f + c max(f - f_k, 0)  over
    f_lo <= f <= f_hi, f_k scanned over the frequencies strictly inside that range.
    Returns (f_k, slope below, slope above) with slopes in decades per Hz, or NaNs when
    fewer than 5 usable frequencies lie in the range."""
    use = (freq >= f_lo) & (freq <= f_hi) & (near > 0) & (far > 0)
    f = freq[use]
    if len(f) < 5:
        return float("nan"), float("nan"), float("nan")
    y = np.log10(far[use] / near[use])
    best = (np.inf, float("nan"), float("nan"), float("nan"))
    for fk in f[1:-1]:
        basis = np.column_stack([np.ones_like(f), f, np.maximum(f - fk, 0.0)])
        coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
        sse = float(np.sum((basis @ coef - y) ** 2))
        if sse < best[0]:
            best = (sse, float(fk), float(coef[1]), float(coef[1] + coef[2]))
    return best[1], best[2], best[3]


def cutoff_ridge(freq, k, image, factor, k_min=0.0, f_mean_max=np.inf):
    """Thesis 5.1.3: per frequency, the mean wave number k > k_min weighted by the
    coefficients above the cut-off, `factor` x the average coefficient of those wave numbers
    at frequencies up to f_mean_max (the whole image by default: then the cut-off depends on
    the sampling rate, since the empty frequencies above the bar's highest enter the mean).
    Returns (mean k per frequency, NaN where nothing is above the cut-off; the cut-off)."""
    columns = k > k_min
    cut = factor * image[freq <= f_mean_max][:, columns].mean()
    rows = image[:, columns]
    weights = np.where(rows > cut, rows, 0.0)
    total = weights.sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_k = np.where(total > 0, weights @ k[columns] / total, np.nan)
    return mean_k, cut


def ridge_slope(freq, mean_k, f_lo, f_hi):
    """Slope of w = 2 pi f against the cut-off-weighted mean k over f_lo <= f <= f_hi
    (least squares through the origin). Returns (slope in m/s, frequencies used)."""
    use = (freq >= f_lo) & (freq <= f_hi) & np.isfinite(mean_k)
    ks, ws = mean_k[use], 2 * np.pi * freq[use]
    if len(ks) < 2:
        return float("nan"), int(len(ks))
    return float(np.sum(ks * ws) / np.sum(ks * ks)), int(len(ks))


def gap_intervals(freq, mean_k, f_lo, f_hi):
    """Band gaps by the cut-off method: maximal runs of consecutive frequencies in
    [f_lo, f_hi] where no coefficient is above the cut-off (mean_k is NaN), as
    [(first frequency, last frequency), ...]."""
    gaps, start = [], None
    inside = np.nonzero((freq >= f_lo) & (freq <= f_hi))[0]
    for j in inside:
        if np.isnan(mean_k[j]):
            start = j if start is None else start
            if j + 1 > inside[-1] or not np.isnan(mean_k[j + 1]):
                gaps.append((float(freq[start]), float(freq[j])))
                start = None
    return gaps


def penetration(spec, near, ratio):
    """Per frequency, the first layer beyond `near` where |F| falls below ratio x its value
    at `near` (the bar's last layer + 1 when it never does)."""
    layers = spec.shape[1]
    below = spec[:, near + 1:] < ratio * spec[:, near:near + 1]
    first = np.argmax(below, axis=1) + near + 1
    return np.where(below.any(axis=1), first, layers)


def ridge_speed(freq, k, image, f_max):
    """Amplitude-weighted fit w = c k of the peak f(k) for k > 0 while the peak lies below
    f_max. Returns (c in m/s, wave numbers used)."""
    ks, ws, weights = [], [], []
    for q in np.nonzero(k > 0)[0]:
        column = image[:, q]
        j = int(np.argmax(column[1:])) + 1
        if freq[j] > f_max:
            break
        ks.append(k[q])
        ws.append(2 * np.pi * freq[j])
        weights.append(column[j])
    ks, ws, weights = map(np.asarray, (ks, ws, weights))
    if len(ks) < 2:
        return float("nan"), 0
    return float(np.sum(weights * ks * ws) / np.sum(weights * ks * ks)), len(ks)


def measure(freq, k, spec, disp, near, far, settings):
    """Every measure above for one pair of images; `settings` holds ratio, factor, k_min,
    cut_fmax (f_mean_max of the cut-off), fit (f_lo, f_hi), gap_range (f_lo, f_hi) and
    knee_from. The knee fit runs from knee_from to the first frequency past the band edge
    at the ratio threshold: the plateau and the fall to the threshold, not the floor beyond.
    cutoff_speed_whole_image is the slope with the cut-off from the whole image."""
    s = settings
    edge = band_edge(freq, spec[:, near], spec[:, far], s["ratio"])
    past = freq[min(int(np.searchsorted(freq, edge)) + 1, len(freq) - 1)]
    f_knee, below, above = knee(freq, spec[:, near], spec[:, far], s["knee_from"], past)
    mean_k, cut = cutoff_ridge(freq, k, disp, s["factor"], s["k_min"], s["cut_fmax"])
    speed, used = ridge_slope(freq, mean_k, *s["fit"])
    whole, _ = ridge_slope(freq, cutoff_ridge(freq, k, disp, s["factor"], s["k_min"])[0],
                           *s["fit"])
    return {
        "band_edge": edge,
        "knee": f_knee,
        "knee_slopes": [below, above],
        "cutoff_speed": speed,
        "cutoff_frequencies": used,
        "cutoff_speed_whole_image": whole,
        "cutoff": float(cut),
        "gaps": gap_intervals(freq, mean_k, *s["gap_range"]),
        "mean_k": mean_k,
    }
