#pragma once
// Mode-number spectra of standing waves in a periodic bar (physics.md 11; thesis 5.2.3):
// the spatial Fourier transform, over the L layers, of a per-layer signal such as the
// layer-mean v_z, at every sample. Mode number kappa has wavelength L / kappa layers;
// bands are kappa = 1 .. B with B = L / 2 (the layer-mean component kappa = 0 is not a
// band). Signals are time-major [T, L] as in run files; spectra are [T, B] with column
// kappa - 1.
//
// Amplitudes are normalised so that a layer profile a sin(2 pi kappa (l + phase) / L)
// has A(kappa) = |a| for every phase when 0 < kappa < L/2, and so does the alternating
// profile +-a at kappa = L/2: A = (2/L) |F_kappa|, and (1/L) |F_kappa| for kappa = L/2,
// with F_kappa = sum_l x_l e^{-2 pi i kappa l / L}. The scaled amplitudes of eq. 5.4
// divide by the sum over the bands, so this choice only weights band L/2 against the
// others.
#include <complex>
#include <span>
#include <vector>

namespace granwave::analysis {

// Number of mode bands of a bar of `layers` layers: layers / 2.
int mode_bands(int layers);

// The amplitude-normalised complex coefficients c_kappa(t) for kappa = 0 .. B, [T, B + 1]
// (column kappa). |c_kappa| is A(kappa); c_0 is the mean of the layer profile.
std::vector<std::complex<double>> mode_coefficients(std::span<const double> signal, int samples,
                                                    int layers);

// A(kappa, t) = |c_kappa(t)| for kappa = 1 .. B, [T, B].
std::vector<double> mode_amplitudes(std::span<const double> signal, int samples, int layers);

// Eq. 5.4: A~(kappa, t) = A(kappa, t) / sum_kappa' A(kappa', t), [T, B]; a sample whose
// bands are all zero stays zero.
std::vector<double> scaled_mode_amplitudes(std::span<const double> amplitudes, int samples,
                                           int bands);

// The signed amplitude of mode kappa in a fixed phase, that of the sample where |c_kappa|
// is largest: Re(c_kappa(t) conj(c_kappa(s))) / |c_kappa(s)|, [T], from mode_coefficients'
// output (`bands` + 1 columns). A standing wave a sin(k z) cos(w t) gives +-a cos(w t): it
// changes sign at the frequency of the mode, while A = |a cos(w t)| "breathes" at twice
// that. Empty if the mode is absent (|c_kappa| never above 1e-12 of the largest
// coefficient of kappa >= 1, i.e. round-off of the other modes, without a phase).
std::vector<double> in_phase_amplitude(std::span<const std::complex<double>> coefficients,
                                       int samples, int bands, int kappa);

// Frequency-mode-number image: the temporal transform of c_kappa(t),
// dt sqrt(|C_kappa(f)|^2 + |C_kappa(-f)|^2), on the frequencies j / (T dt), j = 0 .. T/2,
// for kappa = 1 .. B, [T/2 + 1, B]. The two signs of f are the two directions of travel.
// Over a whole number of periods a standing wave a sin(k z) cos(2 pi f0 t) gives
// dt T |a| / sqrt 2 at (kappa, f0), a travelling wave a cos(k z - 2 pi f0 t) dt T |a|.
std::vector<double> mode_frequency_image(std::span<const double> signal, int samples, int layers,
                                         double dt);

// Frequency of an oscillating signal from its sign changes (zero crossings located by
// linear interpolation between samples): (n - 1) / (2 (t_n - t_1)) for n crossings at
// t_1 .. t_n. NaN with fewer than two crossings. For clean signals only: noise around a
// zero adds crossings.
double oscillation_frequency(std::span<const double> time, std::span<const double> x);

}  // namespace granwave::analysis
