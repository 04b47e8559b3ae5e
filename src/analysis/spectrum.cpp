#include "granwave/analysis/spectrum.hpp"

#include <fftw3.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace granwave {
namespace {

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};
using FftwBuffer = std::unique_ptr<fftw_complex[], FftwFree>;

FftwBuffer allocate(std::size_t n) {
  auto* p = static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (n == 0 ? 1 : n)));
  if (p == nullptr) throw std::bad_alloc();
  return FftwBuffer(p);
}

// Runs one in-place FFTW transform of rank 1 or 2. FFTW_ESTIMATE: no timing-dependent
// planning, so the same input always gives the same bits.
void transform(fftw_complex* data, int rank, const int* dims, int sign) {
  fftw_plan plan = fftw_plan_dft(rank, dims, data, data, sign, FFTW_ESTIMATE);
  if (plan == nullptr) throw std::runtime_error("FFTW could not plan a transform");
  fftw_execute(plan);
  fftw_destroy_plan(plan);
}

}  // namespace

std::vector<double> fft_frequencies(std::size_t n, double spacing) {
  std::vector<double> f(n);
  const double scale = 1.0 / (static_cast<double>(n) * spacing);
  for (std::size_t j = 0; j < n; ++j) {
    const long signed_j =
        j < (n + 1) / 2 ? static_cast<long>(j) : static_cast<long>(j) - static_cast<long>(n);
    f[j] = static_cast<double>(signed_j) * scale;
  }
  return f;
}

std::size_t fft_index_of_centred(std::size_t centred_index, std::size_t n) {
  return (centred_index + (n + 1) / 2) % n;
}

std::vector<double> centred_frequencies(std::size_t n, double spacing) {
  const std::vector<double> f = fft_frequencies(n, spacing);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = f[fft_index_of_centred(i, n)];
  return out;
}

std::size_t positive_bins(std::size_t n) { return n / 2 + 1; }

std::vector<Complex> time_spectrum(std::span<const double> signal, double dt) {
  const std::size_t n = signal.size();
  std::vector<Complex> out(n);
  if (n == 0) return out;
  FftwBuffer buffer = allocate(n);
  for (std::size_t i = 0; i < n; ++i) {
    buffer[i][0] = signal[i];
    buffer[i][1] = 0.0;
  }
  const int dims[1] = {static_cast<int>(n)};
  transform(buffer.get(), 1, dims, FFTW_BACKWARD);  // exp(+i omega t)
  for (std::size_t i = 0; i < n; ++i) out[i] = Complex(buffer[i][0], buffer[i][1]) * dt;
  return out;
}

std::vector<double> power_spectra(std::span<const double> samples, std::size_t rows,
                                  std::size_t columns, double dt) {
  if (samples.size() != rows * columns) throw std::invalid_argument("power_spectra: bad shape");
  const std::size_t bins = positive_bins(rows);
  std::vector<double> out(bins * columns);
  std::vector<double> column(rows);
  for (std::size_t l = 0; l < columns; ++l) {
    for (std::size_t t = 0; t < rows; ++t) column[t] = samples[t * columns + l];
    const std::vector<Complex> a = time_spectrum(column, dt);
    for (std::size_t j = 0; j < bins; ++j) out[j * columns + l] = std::norm(a[j]);
  }
  return out;
}

std::vector<double> space_time_amplitude(std::span<const double> samples, std::size_t rows,
                                         std::size_t columns, double dt, double dz) {
  if (samples.size() != rows * columns)
    throw std::invalid_argument("space_time_amplitude: bad shape");
  std::vector<double> out(rows * columns);
  if (rows == 0 || columns == 0) return out;
  FftwBuffer buffer = allocate(rows * columns);
  for (std::size_t i = 0; i < rows * columns; ++i) {
    buffer[i][0] = samples[i];
    buffer[i][1] = 0.0;
  }
  // One forward transform gives G(j, m) = sum a exp(-i(omega_j t + k_m z)); the wanted
  // exp(+i omega t - i k z) is G at frequency bin -j.
  const int dims[2] = {static_cast<int>(rows), static_cast<int>(columns)};
  transform(buffer.get(), 2, dims, FFTW_FORWARD);
  const double scale = dt * dz;
  for (std::size_t i = 0; i < rows; ++i) {
    const std::size_t j = fft_index_of_centred(i, rows);
    const std::size_t source_row = (rows - j) % rows;
    for (std::size_t c = 0; c < columns; ++c) {
      const std::size_t m = fft_index_of_centred(c, columns);
      const fftw_complex& g = buffer[source_row * columns + m];
      out[i * columns + c] = std::hypot(g[0], g[1]) * scale;
    }
  }
  return out;
}

}  // namespace granwave
