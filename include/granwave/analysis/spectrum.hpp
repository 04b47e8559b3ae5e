#pragma once
// Fourier transforms of sampled signals (FFTW) and their axis conventions.
//
// Sign convention, shared by every transform here: a travelling wave
// a(t, z) = cos(k z - omega t) with omega > 0 and k > 0 (moving towards +z) shows up at
// positive frequency AND positive wave number. In time the transform is
// A(omega) = dt * sum_n a(t_n) exp(+i omega t_n); in space exp(-i k z). A receiver that sees
// the signal of another one delayed by tau therefore has A2 = A1 exp(+i omega tau).
//
// Axes come in two orders: "FFT order" (0, 1, ..., n/2-1, -n/2, ..., -1 bins for even n, as
// FFTW returns them) and "centred order" (zero in the middle: bin index i - n/2 for even n,
// i - (n-1)/2 for odd n), which is what images and files use.
#include <complex>
#include <span>
#include <vector>

namespace granwave {

using Complex = std::complex<double>;

// Frequencies (cycles per unit of `spacing`) of an n-point transform, FFT order:
// j / (n * spacing) for j < (n+1)/2, (j - n) / (n * spacing) above.
std::vector<double> fft_frequencies(std::size_t n, double spacing);
// The same values in centred order (ascending, zero at index n/2).
std::vector<double> centred_frequencies(std::size_t n, double spacing);
// Index in FFT order of the bin that sits at `centred_index` in centred order.
std::size_t fft_index_of_centred(std::size_t centred_index, std::size_t n);

// The time transform of one real signal sampled every `dt`, scaled by dt (so that its
// modulus approximates the continuous transform), FFT order, n = signal.size() bins.
std::vector<Complex> time_spectrum(std::span<const double> signal, double dt);

// Non-negative-frequency half of a time transform: bins 0 .. n/2 (inclusive).
std::size_t positive_bins(std::size_t n);

// |time_spectrum|^2 of every column of `samples` ([T, L] row-major), bins 0 .. T/2:
// result [positive_bins(T), L] row-major. The frequency-space diagram.
std::vector<double> power_spectra(std::span<const double> samples, std::size_t rows,
                                  std::size_t columns, double dt);

// Two-dimensional transform over (time, layer) of `samples` ([T, L] row-major), with the
// sign convention above, moduli only, in centred order on both axes: result [T, L]
// row-major, row = frequency bin, column = wave-number bin. Scaled by dt * dz.
std::vector<double> space_time_amplitude(std::span<const double> samples, std::size_t rows,
                                         std::size_t columns, double dt, double dz);

}  // namespace granwave
