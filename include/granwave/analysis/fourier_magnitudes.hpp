#pragma once
// Magnitudes of discrete Fourier transforms of layer signals, for ensemble averages of
// |F| (physics.md 8; thesis 5.1.3): per realization first, then averaged, so that
// incoherent scattered parts do not cancel as they would in F of the mean signal.
// Signals are time-major [T, L] (sample t of layer l at t * L + l), as in run files.
// Transforms use FFTW_ESTIMATE plans on fftw_malloc'd buffers, so that the same input
// gives the same bits on every run.
#include <span>
#include <vector>

namespace granwave {

// Non-negative frequencies j / (T dt), j = 0 .. T/2 [Hz].
std::vector<double> signal_frequencies(int samples, double dt);
// Wavenumbers 2 pi q' / (L dz), q' = q - L/2 for q = 0 .. L-1 [rad/m], ascending.
std::vector<double> signal_wavenumbers(int layers, double dz);

// Frequency-space diagram: dt * |sum_t x(t, l) e^{-2 pi i j t / T}| for each layer,
// [T/2 + 1, L] (frequency-major).
std::vector<double> time_fourier_magnitude(std::span<const double> signal, int samples, int layers,
                                           double dt);

// Dispersion image: dt dz |sum_{t,l} x(t, l) e^{-i(2 pi j t / T - k l dz)}| on the grid of
// signal_frequencies x signal_wavenumbers, [T/2 + 1, L]; a wave travelling towards +z,
// x ~ cos(k z - w t), lies at k > 0.
std::vector<double> space_time_fourier_magnitude(std::span<const double> signal, int samples,
                                                 int layers, double dt, double dz);

}  // namespace granwave
