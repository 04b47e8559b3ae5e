"""scripts/poly_spectra.py on synthetic images with known answers: the knee of a
transmission curve, the band edge at a threshold, the cut-off ridge slope and the band
gaps of the cut-off method (docs/validation.md, "Weak polydispersity")."""
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import poly_spectra as ps  # noqa: E402

FREQ = np.arange(0, 60001, 500.0)  # Hz


def transmission(f_knee, decades_per_khz):
    """far/near = 1 below f_knee, then falling by `decades_per_khz` decades per kHz."""
    near = np.full_like(FREQ, 2.0)
    far = near * 10 ** (-decades_per_khz * np.maximum(FREQ - f_knee, 0) / 1e3)
    return near, far


def dispersion_image(speed, k, gaps=()):
    """A ridge f = speed k / 2 pi of height 100 on a floor of 1 at every k > 0, with the
    ridge removed at the frequencies of `gaps` ((lo, hi) in Hz)."""
    image = np.ones((len(FREQ), len(k)))
    for j, f in enumerate(FREQ):
        if any(lo <= f <= hi for lo, hi in gaps):
            continue
        q = int(np.argmin(np.abs(k - 2 * np.pi * f / speed)))
        if k[q] > 0:
            image[j, q] = 100.0
    return image


class Knee(unittest.TestCase):
    def test_break_of_a_flat_then_falling_curve(self):
        near, far = transmission(9e3, 1 / 3)
        f_knee, below, above = ps.knee(FREQ, near, far, 1e3, 24e3)
        self.assertEqual(f_knee, 9e3)
        self.assertAlmostEqual(below, 0.0, places=12)
        self.assertAlmostEqual(above * 1e3, -1 / 3, places=9)

    def test_follows_the_break_and_ignores_noise(self):
        rng = np.random.default_rng(7)
        near, far = transmission(12.5e3, 0.5)
        far = far * 10 ** rng.normal(0, 0.02, len(FREQ))
        f_knee, _, _ = ps.knee(FREQ, near, far, 1e3, 25e3)
        self.assertLessEqual(abs(f_knee - 12.5e3), 500.0)

    def test_band_edge_lies_where_the_ratio_crosses_the_threshold(self):
        near, far = transmission(9e3, 0.3)
        # ratio 10^(-0.3 (f - 9 kHz)/kHz) crosses 0.1 at 12.33 kHz and 0.01 at 15.67 kHz,
        # between grid points (a crossing on one would be decided by the last bit)
        self.assertEqual(ps.band_edge(FREQ, near, far, 0.1), 12e3)
        self.assertEqual(ps.band_edge(FREQ, near, far, 0.01), 15.5e3)

    def test_measure_fits_the_knee_up_to_the_band_edge_not_the_floor_beyond(self):
        near, far = transmission(8e3, 0.45)  # crosses 0.1 at 10.22 kHz, off the grid
        far = np.maximum(far, 0.02 * near)  # a floor from 11.8 kHz on, as scattering leaves
        spec = np.column_stack([near, far])
        k = np.array([-1.0, 1.0])
        settings = {"ratio": 0.1, "factor": 6.0, "k_min": 0.0, "cut_fmax": np.inf,
                    "fit": (2e3, 8e3), "gap_range": (1e3, 40e3), "knee_from": 1e3}
        m = ps.measure(FREQ, k, spec, np.ones((len(FREQ), 2)), 0, 1, settings)
        self.assertEqual(m["band_edge"], 10e3)
        self.assertEqual(m["knee"], 8e3)
        # over 1 .. 2 x 10 kHz the floor pulls the break away from 8 kHz
        self.assertNotEqual(ps.knee(FREQ, near, far, 1e3, 20e3)[0], 8e3)

    def test_too_few_frequencies_give_nan(self):
        near, far = transmission(9e3, 1 / 3)
        self.assertTrue(np.isnan(ps.knee(FREQ, near, far, 1e3, 2e3)[0]))


class CutoffMethod(unittest.TestCase):
    K = 2 * np.pi * (np.arange(200) - 100) / (200 * 1.414e-3)

    def test_ridge_slope_is_the_speed(self):
        image = dispersion_image(174.0, self.K)
        mean_k, cut = ps.cutoff_ridge(FREQ, self.K, image, 6.0)
        self.assertGreater(cut, 1.0)
        self.assertLess(cut, 100.0)
        speed, used = ps.ridge_slope(FREQ, mean_k, 2e3, 8e3)
        self.assertEqual(used, 13)
        self.assertLess(abs(speed - 174.0) / 174.0, 0.02)

    def test_gaps_are_the_frequencies_without_a_coefficient_above_the_cut_off(self):
        image = dispersion_image(174.0, self.K, gaps=[(18e3, 21e3), (30e3, 30e3)])
        mean_k, _ = ps.cutoff_ridge(FREQ, self.K, image, 6.0)
        gaps = ps.gap_intervals(FREQ, mean_k, 1e3, 40e3)
        self.assertEqual(gaps, [(18e3, 21e3), (30e3, 30e3)])

    def test_a_gap_reaching_the_end_of_the_range_is_closed_there(self):
        image = dispersion_image(174.0, self.K, gaps=[(38e3, 45e3)])
        mean_k, _ = ps.cutoff_ridge(FREQ, self.K, image, 6.0)
        self.assertEqual(ps.gap_intervals(FREQ, mean_k, 1e3, 40e3), [(38e3, 40e3)])

    def test_cut_off_from_a_band_of_frequencies_is_higher_than_from_the_whole_image(self):
        image = dispersion_image(174.0, self.K)
        image[FREQ > 50e3] = 0.1  # nothing propagates there: only a low floor
        _, whole = ps.cutoff_ridge(FREQ, self.K, image, 6.0)
        _, band = ps.cutoff_ridge(FREQ, self.K, image, 6.0, f_mean_max=50e3)
        self.assertAlmostEqual(band, 6.0 * image[FREQ <= 50e3][:, self.K > 0].mean())
        self.assertGreater(band, whole)

    def test_k_min_leaves_out_the_long_waves(self):
        image = dispersion_image(174.0, self.K)
        mean_k, _ = ps.cutoff_ridge(FREQ, self.K, image, 6.0, k_min=200.0)
        # f = 174 * 200 / 2 pi = 5.5 kHz: the ridge below it has no wave number left
        self.assertTrue(np.all(np.isnan(mean_k[(FREQ > 0) & (FREQ < 5e3)])))
        self.assertTrue(np.all(np.isfinite(mean_k[(FREQ > 6e3) & (FREQ < 40e3)])))


class Penetration(unittest.TestCase):
    def test_first_layer_below_the_ratio(self):
        layers = np.arange(50)
        decay = np.array([0.0, 0.11, 0.45])  # per layer, in decades: 10 and 3 layers to 0.1
        spec = 10 ** (-np.outer(decay, layers))
        depth = ps.penetration(spec, 10, 0.1)
        self.assertEqual(list(depth), [50, 20, 13])


if __name__ == "__main__":
    unittest.main()
