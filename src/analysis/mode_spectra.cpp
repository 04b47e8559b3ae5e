#include "granwave/analysis/mode_spectra.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fftw_buffer.hpp"
#include "granwave/analysis/fourier_magnitudes.hpp"

namespace granwave::analysis {

namespace {

using analysis_detail::fftw_buffer;

void check_shape(std::span<const double> signal, int samples, int layers) {
  if (samples < 1 || layers < 2 ||
      signal.size() != static_cast<std::size_t>(samples) * static_cast<std::size_t>(layers))
    throw std::invalid_argument("mode spectra: signal is not [samples, layers] with layers >= 2");
}

// (2/L), or (1/L) for the alternating mode kappa = L/2 of an even L.
double amplitude_norm(int kappa, int layers) { return (2 * kappa == layers ? 1.0 : 2.0) / layers; }

}  // namespace

int mode_bands(int layers) { return layers / 2; }

std::vector<std::complex<double>> mode_coefficients(std::span<const double> signal, int samples,
                                                    int layers) {
  check_shape(signal, samples, layers);
  const int columns = mode_bands(layers) + 1;  // r2c gives kappa = 0 .. L/2
  auto in = fftw_buffer<double>(layers);
  auto out = fftw_buffer<fftw_complex>(columns);
  fftw_plan plan = fftw_plan_dft_r2c_1d(layers, in.get(), out.get(), FFTW_ESTIMATE);
  std::vector<std::complex<double>> c(static_cast<std::size_t>(samples) * columns);
  for (int t = 0; t < samples; ++t) {
    for (int l = 0; l < layers; ++l) in[l] = signal[static_cast<std::size_t>(t) * layers + l];
    fftw_execute(plan);
    for (int kappa = 0; kappa < columns; ++kappa) {
      // kappa = 0 is the mean: 1/L like the alternating mode.
      const double norm = kappa == 0 ? 1.0 / layers : amplitude_norm(kappa, layers);
      c[static_cast<std::size_t>(t) * columns + kappa] = {norm * out[kappa][0],
                                                          norm * out[kappa][1]};
    }
  }
  fftw_destroy_plan(plan);
  return c;
}

std::vector<double> mode_amplitudes(std::span<const double> signal, int samples, int layers) {
  const std::vector<std::complex<double>> c = mode_coefficients(signal, samples, layers);
  const int bands = mode_bands(layers);
  std::vector<double> a(static_cast<std::size_t>(samples) * bands);
  for (int t = 0; t < samples; ++t)
    for (int kappa = 1; kappa <= bands; ++kappa)
      a[static_cast<std::size_t>(t) * bands + kappa - 1] =
          std::abs(c[static_cast<std::size_t>(t) * (bands + 1) + kappa]);
  return a;
}

std::vector<double> scaled_mode_amplitudes(std::span<const double> amplitudes, int samples,
                                           int bands) {
  if (samples < 1 || bands < 1 ||
      amplitudes.size() != static_cast<std::size_t>(samples) * static_cast<std::size_t>(bands))
    throw std::invalid_argument("scaled mode amplitudes: input is not [samples, bands]");
  std::vector<double> scaled(amplitudes.begin(), amplitudes.end());
  for (int t = 0; t < samples; ++t) {
    double total = 0.0;
    for (int b = 0; b < bands; ++b) total += scaled[static_cast<std::size_t>(t) * bands + b];
    if (total <= 0.0) continue;
    for (int b = 0; b < bands; ++b) scaled[static_cast<std::size_t>(t) * bands + b] /= total;
  }
  return scaled;
}

std::vector<double> in_phase_amplitude(std::span<const std::complex<double>> coefficients,
                                       int samples, int bands, int kappa) {
  const std::size_t columns = static_cast<std::size_t>(bands) + 1;
  if (samples < 1 || coefficients.size() != static_cast<std::size_t>(samples) * columns)
    throw std::invalid_argument("in-phase amplitude: coefficients are not [samples, bands + 1]");
  if (kappa < 0 || kappa > bands)
    throw std::invalid_argument("in-phase amplitude: mode number out of range");
  std::size_t reference = 0;
  double largest = 0.0;  // over all samples and bands kappa >= 1
  for (int t = 0; t < samples; ++t) {
    for (std::size_t k = 1; k < columns; ++k)
      largest = std::max(largest, std::abs(coefficients[t * columns + k]));
    if (std::abs(coefficients[t * columns + kappa]) >
        std::abs(coefficients[reference * columns + kappa]))
      reference = t;
  }
  const std::complex<double> at = coefficients[reference * columns + kappa];
  if (std::abs(at) <= 1e-12 * largest || std::abs(at) == 0.0) return {};
  const std::complex<double> phase = std::conj(at) / std::abs(at);
  std::vector<double> p(samples);
  for (int t = 0; t < samples; ++t) p[t] = (coefficients[t * columns + kappa] * phase).real();
  return p;
}

std::vector<double> mode_frequency_image(std::span<const double> signal, int samples, int layers,
                                         double dt) {
  check_shape(signal, samples, layers);
  // Column q of the space-time magnitude holds spatial frequency m = (L/2 - q) mod L of
  // FFTW's e^{-2 pi i m l / L}, so +kappa is column L/2 - kappa and -kappa column L/2 + kappa
  // (both column 0 for kappa = L/2). C_kappa(-f) = (norm) conj(F(-kappa, f)) for a real
  // signal, so the two columns are the two signs of f.
  const std::vector<double> m = space_time_fourier_magnitude(signal, samples, layers, dt, 1.0);
  const int bins = samples / 2 + 1, bands = mode_bands(layers);
  std::vector<double> image(static_cast<std::size_t>(bins) * bands);
  for (int j = 0; j < bins; ++j)
    for (int kappa = 1; kappa <= bands; ++kappa) {
      const int plus = ((layers / 2 - kappa) % layers + layers) % layers;
      const int minus = (layers / 2 + kappa) % layers;
      const double a = m[static_cast<std::size_t>(j) * layers + plus];
      const double b = m[static_cast<std::size_t>(j) * layers + minus];
      image[static_cast<std::size_t>(j) * bands + kappa - 1] =
          amplitude_norm(kappa, layers) * std::hypot(a, b);
    }
  return image;
}

double oscillation_frequency(std::span<const double> time, std::span<const double> x) {
  if (time.size() != x.size())
    throw std::invalid_argument("oscillation frequency: time and signal differ in length");
  double first = 0.0, last = 0.0;
  long crossings = 0;
  // A sign change between two nonzero samples (zeros in between skipped), placed by
  // interpolating between them: a signal touching zero does not cross it.
  std::size_t previous = x.size();
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] == 0.0) continue;
    if (previous < x.size() && (x[i] > 0.0) != (x[previous] > 0.0)) {
      const double at =
          time[previous] + (time[i] - time[previous]) * x[previous] / (x[previous] - x[i]);
      if (crossings == 0) first = at;
      last = at;
      ++crossings;
    }
    previous = i;
  }
  if (crossings < 2 || last <= first) return std::numeric_limits<double>::quiet_NaN();
  return double(crossings - 1) / (2.0 * (last - first));
}

}  // namespace granwave::analysis
