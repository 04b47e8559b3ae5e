#include "granwave/analysis/spectral_ratio.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "granwave/analysis/spectrum.hpp"
#include "granwave/analysis/time_of_flight.hpp"

namespace granwave {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Delay of signal 2 behind signal 1 (lag of the largest cross-correlation, lag >= 0), used
// only to pick the 2 pi branch of the phase at the bottom of the band.
double delay_estimate(std::span<const double> a, std::span<const double> b, double dt) {
  const std::size_t n = std::min(a.size(), b.size());
  double best = -INFINITY;
  std::size_t best_lag = 0;
  for (std::size_t lag = 0; lag < n; ++lag) {
    double c = 0.0;
    for (std::size_t i = 0; i + lag < n; ++i) c += a[i] * b[i + lag];
    if (c > best) {
      best = c;
      best_lag = lag;
    }
  }
  return static_cast<double>(best_lag) * dt;
}

}  // namespace

SpectralRatio spectral_ratio(std::span<const double> s1, std::span<const double> s2, double dt,
                             double dx, const SpectralRatioOptions& options) {
  if (s1.size() != s2.size())
    throw std::invalid_argument("spectral_ratio: signals differ in length");
  if (!(dx > 0.0)) throw std::invalid_argument("spectral_ratio: dx must be > 0");
  SpectralRatio out;
  const std::size_t n = s1.size();
  if (n < 4) return out;
  const std::vector<Complex> a1 = time_spectrum(s1, dt), a2 = time_spectrum(s2, dt);
  const std::vector<double> f = fft_frequencies(n, dt);
  const std::size_t bins = positive_bins(n);
  double top1 = 0.0, top2 = 0.0;
  for (std::size_t j = 0; j < bins; ++j) {
    top1 = std::max(top1, std::abs(a1[j]));
    top2 = std::max(top2, std::abs(a2[j]));
  }
  auto usable = [&](std::size_t j) {
    return std::abs(a1[j]) > options.noise_floor * top1 &&
           std::abs(a2[j]) > options.noise_floor * top2;
  };
  std::size_t lo = std::max<std::size_t>(options.first_bin, 1);
  while (lo < bins && !usable(lo)) ++lo;
  if (lo >= bins) return out;
  std::size_t hi = lo;
  while (hi + 1 < bins && usable(hi + 1)) ++hi;

  const double tau = delay_estimate(s1, s2, dt);
  double previous = 0.0;
  std::vector<Complex> g;
  for (std::size_t j = lo; j <= hi; ++j) {
    const Complex ratio = a2[j] / a1[j];
    double phase = std::arg(ratio);
    // First bin: the branch nearest omega * tau; then continuity with the previous bin.
    const double target = j == lo ? kTwoPi * f[j] * tau : previous;
    phase += kTwoPi * std::round((target - phase) / kTwoPi);
    previous = phase;
    g.emplace_back(std::log(std::abs(ratio)), phase);
    const double omega = kTwoPi * f[j];
    const double re_k = phase / dx, im_k = -std::log(std::abs(ratio)) / dx;
    out.frequency.push_back(f[j]);
    out.amplitude_1.push_back(std::abs(a1[j]));
    out.amplitude_2.push_back(std::abs(a2[j]));
    out.re_k.push_back(re_k);
    out.im_k.push_back(im_k);
    out.phase_velocity.push_back(omega / re_k);
    out.inv_q.push_back(2.0 * im_k / re_k);
  }
  const std::size_t m = out.frequency.size();
  out.group_velocity.resize(m, std::nan(""));
  for (std::size_t i = 0; i < m && m >= 2; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == m ? i : i + 1;
    out.group_velocity[i] =
        kTwoPi * (out.frequency[b] - out.frequency[a]) / (out.re_k[b] - out.re_k[a]);
  }
  const double f_top =
      m == 0 ? 0.0
             : out.frequency.front() +
                   options.constant_q_fraction * (out.frequency.back() - out.frequency.front());
  std::vector<double> omega, re_g, im_g;
  for (std::size_t i = 0; i < m && out.frequency[i] <= f_top; ++i) {
    omega.push_back(kTwoPi * out.frequency[i]);
    re_g.push_back(g[i].real());
    im_g.push_back(g[i].imag());
  }
  if (omega.size() >= 2) {
    const double slope_re = fit_line(omega, re_g).slope, slope_im = fit_line(omega, im_g).slope;
    out.constant_q_velocity = dx / slope_im;
    out.constant_q_inv_q = -2.0 * out.constant_q_velocity * slope_re / dx;
  }
  return out;
}

}  // namespace granwave
