#include "granwave/analysis/fourier_magnitudes.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "fftw_buffer.hpp"

namespace granwave {

namespace {

using analysis_detail::fftw_buffer;

void check_shape(std::span<const double> signal, int samples, int layers) {
  if (samples < 1 || layers < 1 ||
      signal.size() != static_cast<std::size_t>(samples) * static_cast<std::size_t>(layers))
    throw std::invalid_argument("Fourier magnitudes: signal is not [samples, layers]");
}

}  // namespace

std::vector<double> signal_frequencies(int samples, double dt) {
  std::vector<double> f(samples / 2 + 1);
  for (std::size_t j = 0; j < f.size(); ++j) f[j] = double(j) / (samples * dt);
  return f;
}

std::vector<double> signal_wavenumbers(int layers, double dz) {
  std::vector<double> k(layers);
  for (int q = 0; q < layers; ++q)
    k[q] = 2.0 * std::numbers::pi * double(q - layers / 2) / (layers * dz);
  return k;
}

std::vector<double> time_fourier_magnitude(std::span<const double> signal, int samples, int layers,
                                           double dt) {
  check_shape(signal, samples, layers);
  const int bins = samples / 2 + 1;
  auto in = fftw_buffer<double>(samples);
  auto out = fftw_buffer<fftw_complex>(bins);
  fftw_plan plan = fftw_plan_dft_r2c_1d(samples, in.get(), out.get(), FFTW_ESTIMATE);
  std::vector<double> magnitude(static_cast<std::size_t>(bins) * layers);
  for (int l = 0; l < layers; ++l) {
    for (int t = 0; t < samples; ++t) in[t] = signal[static_cast<std::size_t>(t) * layers + l];
    fftw_execute(plan);
    for (int j = 0; j < bins; ++j)
      magnitude[static_cast<std::size_t>(j) * layers + l] = dt * std::hypot(out[j][0], out[j][1]);
  }
  fftw_destroy_plan(plan);
  return magnitude;
}

std::vector<double> space_time_fourier_magnitude(std::span<const double> signal, int samples,
                                                 int layers, double dt, double dz) {
  check_shape(signal, samples, layers);
  const int bins = samples / 2 + 1;
  // Layer-major input [L, T]: the half-spectrum axis of r2c is then time.
  auto in = fftw_buffer<double>(static_cast<std::size_t>(samples) * layers);
  auto out = fftw_buffer<fftw_complex>(static_cast<std::size_t>(bins) * layers);
  fftw_plan plan = fftw_plan_dft_r2c_2d(layers, samples, in.get(), out.get(), FFTW_ESTIMATE);
  for (int l = 0; l < layers; ++l)
    for (int t = 0; t < samples; ++t)
      in[static_cast<std::size_t>(l) * samples + t] =
          signal[static_cast<std::size_t>(t) * layers + l];
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  // FFTW's e^{-i(kz + wt)} puts cos(kz - wt) at (-k, +w): row m of the output holds
  // wavenumber -2 pi m / (L dz), so output column q (k' = q - L/2) comes from
  // m = (L/2 - q) mod L.
  std::vector<double> magnitude(static_cast<std::size_t>(bins) * layers);
  for (int q = 0; q < layers; ++q) {
    const int m = ((layers / 2 - q) % layers + layers) % layers;
    for (int j = 0; j < bins; ++j) {
      const fftw_complex& c = out[static_cast<std::size_t>(m) * bins + j];
      magnitude[static_cast<std::size_t>(j) * layers + q] = dt * dz * std::hypot(c[0], c[1]);
    }
  }
  return magnitude;
}

}  // namespace granwave
