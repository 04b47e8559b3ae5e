#!/usr/bin/python3
"""Why the S first lobe at k_t/k_n = 2 outruns the Bloch long-wave slope (validation.md).

s_lobe_group_velocity.py LATTICE.h5 RUN.h5 [FIELD]

LATTICE.h5: `granwave lattice --out` of the run's input (along z); RUN.h5: the S-wave run
(`granwave run`), FIELD its transverse velocity (default v_x). Prints, one `key value` a
line:
- the S branch's long-wave slope and its largest group velocity d omega/dk (central
  differences of the tracked branch), with the k and f where it peaks;
- the first-lobe speed (the same first-lobe rule as src/analysis/time_of_flight.cpp:
  first local maximum after |v| exceeds 10 % of its largest value) fitted over several
  layer ranges, and over sliding 40-layer windows with the lobe's frequency (its width,
  zero crossing to zero crossing, read as half a period), its k on the S branch and the
  group velocity there;
- the same rule at 30 % and 50 %, and at 10 % on the signal low-passed into the gap
  between the S band and the spin bands (zero-padded FFT, a cosine roll-off from the
  S branch's highest to the R_s branch's lowest frequency, 77.7 to 92.0 kHz for
  k_t/k_n = 2), which keeps the S branch's content only;
- the spacing of the first two local maxima after the 10 % crossing, as a frequency;
- the wave energy's spread and when its extremes occur.
"""
import sys

import h5py
import numpy as np


def refuse(message):
    print(message, file=sys.stderr)
    sys.exit(2)


def s_branch(path):
    with h5py.File(path, "r") as f:
        if "lattice" not in f:
            refuse(f"s_lobe_group_velocity: {path} is not a `granwave lattice --out` file")
        g = f["lattice"]
        labels = g.attrs["labels"].split()
        k, freq = g["k"][:], g["frequency"][:]
        slope = float(g.attrs["slope_S"][0])
    b = labels.index("S")
    spins = [j for j, name in enumerate(labels) if name == "R_s"]
    gap = (freq[:, b].max(), freq[:, spins].min())
    return k, 2 * np.pi * freq[:, b], slope, gap


def first_lobe(s, dt, threshold=0.1):
    """Peak time (parabola-refined), and the zero crossings bracketing the lobe."""
    peak = np.abs(s).max()
    above = np.nonzero(np.abs(s) > threshold * peak)[0]
    if peak == 0 or len(above) == 0:
        return None
    k = above[0]
    sign = 1.0 if s[k] > 0 else -1.0
    while k + 1 < len(s) and sign * s[k + 1] >= sign * s[k]:
        k += 1
    if k == 0 or k + 1 >= len(s):
        return None
    a, b, c = s[k - 1], s[k], s[k + 1]
    curv = a - 2 * b + c
    t_peak = (k + (0.5 * (a - c) / curv if curv != 0 else 0.0)) * dt
    j = k
    while j > 0 and sign * s[j - 1] > 0:
        j -= 1
    t_start = (j - 1 + s[j - 1] / (s[j - 1] - s[j])) * dt if j > 0 else 0.0
    j = k
    while j + 1 < len(s) and sign * s[j + 1] > 0:
        j += 1
    t_end = (j + s[j] / (s[j] - s[j + 1])) * dt if j + 1 < len(s) else np.nan
    return t_peak, t_start, t_end


def lobe_speed(v, z, dt, layers, threshold):
    peak = np.array([x[0] if x else np.nan for x in (first_lobe(v[:, l], dt, threshold)
                                                     for l in range(v.shape[1]))])
    sel = layers[np.isfinite(peak[layers])]
    return np.polyfit(peak[sel], z[sel], 1)[0]


def low_pass(v, dt, gap):
    """Zero-phase low pass, 1 below gap[0] and 0 above gap[1]; padded against wrap-around."""
    n = 2 * v.shape[0]
    f = np.fft.rfftfreq(n, dt)
    rise = np.clip((gap[1] - f) / (gap[1] - gap[0]), 0.0, 1.0)
    gain = 0.5 - 0.5 * np.cos(np.pi * rise)
    return np.fft.irfft(np.fft.rfft(v, n=n, axis=0) * gain[:, None], n=n, axis=0)[: v.shape[0]]


def ripple_frequency(s, dt, threshold=0.1):
    """1 / spacing of the first two local maxima (same sign) after the threshold."""
    k = int(np.argmax(np.abs(s) > threshold * np.abs(s).max()))
    sign = np.sign(s[k])
    tops = [j for j in range(k, len(s) - 1) if sign * s[j] >= sign * s[j - 1] and
            sign * s[j] > sign * s[j + 1]]
    return 1.0 / ((tops[1] - tops[0]) * dt) if len(tops) > 1 else np.nan


def main(lattice_path, run_path, field="v_x"):
    k, omega, slope, gap = s_branch(lattice_path)
    vg = np.gradient(omega, k)
    top = int(np.argmax(vg))
    print(f"bloch_slope_S {slope:.2f}")
    print(f"bloch_max_group_velocity_S {vg[top]:.2f}")
    print(f"bloch_max_group_velocity_at_k {k[top]:.1f}")
    print(f"bloch_max_group_velocity_at_f {omega[top] / (2 * np.pi):.0f}")
    print(f"bloch_S_band_top {gap[0]:.0f} bloch_R_s_band_bottom {gap[1]:.0f}")
    with h5py.File(run_path, "r") as f:
        if "signals" not in f or field not in f["signals"]:
            refuse(f"s_lobe_group_velocity: {run_path} has no /signals/{field}")
        t = f["signals/time"][:]
        z = f["signals/layer_z"][:]
        v = f["signals/" + field][:]
        ekin, epot = f["signals/global/ekin"][:], f["signals/global/epot"][:]
    dt = t[1] - t[0]
    lobes = [first_lobe(v[:, l], dt) for l in range(v.shape[1])]
    peak = np.array([x[0] if x else np.nan for x in lobes])
    width = np.array([x[2] - x[1] if x else np.nan for x in lobes])
    layers = v.shape[1]
    for lo, hi in ((10, 80), (10, 150), (50, 150), (80, 180), (10, layers - 11)):
        sel = np.arange(lo, min(hi, layers - 1) + 1)
        sel = sel[np.isfinite(peak[sel])]
        print(f"lobe_speed_layers_{lo}_{hi} {np.polyfit(peak[sel], z[sel], 1)[0]:.2f}")
    for lo in range(10, layers - 50, 40):
        sel = np.arange(lo, lo + 41)
        sel = sel[np.isfinite(peak[sel])]
        local = np.polyfit(peak[sel], z[sel], 1)[0]
        # Half a period per lobe: f = 1 / (2 width); its k and group velocity on the branch.
        f_lobe = 1.0 / (2.0 * np.nanmedian(width[sel]))
        k_lobe = np.interp(2 * np.pi * f_lobe, omega, k)
        print(f"window_{lo}_{lo + 40} speed {local:.2f} lobe_f {f_lobe:.0f} "
              f"lobe_k {k_lobe:.0f} bloch_vg_at_lobe {np.interp(k_lobe, k, vg):.2f}")
    fit = np.arange(10, min(150, layers - 1) + 1)
    for threshold in (0.1, 0.3, 0.5):
        print(f"lobe_speed_threshold_{threshold} {lobe_speed(v, z, dt, fit, threshold):.2f}")
    smooth = low_pass(v, dt, gap)
    for threshold in (0.1, 0.3, 0.5):
        print(f"lobe_speed_S_band_only_threshold_{threshold} "
              f"{lobe_speed(smooth, z, dt, fit, threshold):.2f}")
    ripple = [ripple_frequency(v[:, l], dt) for l in fit]
    print(f"front_ripple_frequency_median {np.nanmedian(ripple):.0f}")
    wave = ekin + (epot - epot[0])
    print(f"energy_drift {(wave.max() - wave.min()) / ekin[0]:.3e}")
    print(f"energy_max_at_t {t[np.argmax(wave)]:.3g} energy_min_at_t {t[np.argmin(wave)]:.3g}")
    print(f"energy_final_over_initial_minus_1 {wave[-1] / ekin[0] - 1:.3e}")


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(*sys.argv[1:])
