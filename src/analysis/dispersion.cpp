#include "granwave/analysis/dispersion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "granwave/analysis/spectrum.hpp"

namespace granwave {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoPi = 2.0 * std::numbers::pi;

}  // namespace

DispersionImage dispersion_image(std::span<const double> samples, std::size_t rows,
                                 std::size_t columns, double dt, double dz) {
  DispersionImage image;
  image.frequency = centred_frequencies(rows, dt);
  image.wavenumber = centred_frequencies(columns, dz);
  image.amplitude = space_time_amplitude(samples, rows, columns, dt, dz);
  return image;
}

std::vector<double> ridge(const DispersionImage& image, double phi) {
  const std::size_t nk = image.wavenumber.size();
  std::vector<double> out(nk, kNaN);
  // Scaled to the largest amplitude first, so that F^phi cannot underflow.
  double top = 0.0;
  for (double a : image.amplitude) top = std::max(top, a);
  if (top == 0.0) return out;
  for (std::size_t c = 0; c < nk; ++c) {
    double weight = 0.0, moment = 0.0;
    for (std::size_t r = image.frequency.size() / 2 + 1; r < image.frequency.size(); ++r) {
      const double w = std::pow(image.at(r, c) / top, phi);
      weight += w;
      moment += w * kTwoPi * image.frequency[r];
    }
    if (weight > 0.0) out[c] = moment / weight;
  }
  return out;
}

double fit_sine_branch(const DispersionImage& image, std::span<const double> ridge_omega,
                       double layer_spacing, bool negative_branch, double max_kl0) {
  double numerator = 0.0, denominator = 0.0;
  for (std::size_t c = 0; c < image.wavenumber.size(); ++c) {
    const double k = image.wavenumber[c];
    const double kl0 = kTwoPi * std::abs(k) * layer_spacing;
    if ((negative_branch ? -k : k) <= 0.0 || kl0 > max_kl0 * (1.0 + 1e-12) ||
        std::isnan(ridge_omega[c]))
      continue;
    double power = 0.0;
    for (std::size_t r = image.frequency.size() / 2 + 1; r < image.frequency.size(); ++r)
      power += image.at(r, c) * image.at(r, c);
    const double s = std::sin(kl0 / 2.0);
    numerator += power * s * ridge_omega[c];
    denominator += power * s * s;
  }
  return denominator > 0.0 ? numerator / denominator : kNaN;
}

SineBranchFit checked_sine_branch(const DispersionImage& image, std::span<const double> ridge_omega,
                                  double layer_spacing, bool negative_branch, double tolerance) {
  SineBranchFit fit;
  const char* side = negative_branch ? "k < 0" : "k > 0";
  fit.whole = fit_sine_branch(image, ridge_omega, layer_spacing, negative_branch);
  fit.long_wave =
      fit_sine_branch(image, ridge_omega, layer_spacing, negative_branch, std::numbers::pi / 2);
  fit.omega0 = kNaN;
  char why[512];
  if (std::isnan(fit.whole) || std::isnan(fit.long_wave) || !(fit.long_wave > 0.0)) {
    std::snprintf(why, sizeof why, "no %s column of the image holds a wave to fit", side);
    fit.refusal = why;
    return fit;
  }
  const double apart = std::abs(fit.whole / fit.long_wave - 1.0);
  if (apart > tolerance) {
    std::snprintf(why, sizeof why,
                  "the %s ridge is not the sine omega0 sin(|k| l0/2): fitted over the whole "
                  "zone it gives omega0 = %.6g rad/s, over the long waves (|k| l0 <= pi/2) "
                  "%.6g rad/s, %.1f %% apart (more than %.3g %%); the branch is not a sine "
                  "(as the S branch with stiff tangential springs, thesis Fig. 4.7, or a "
                  "wave along the crystal's x) or the image holds more than one branch",
                  side, fit.whole, fit.long_wave, 100.0 * apart, 100.0 * tolerance);
    fit.refusal = why;
    return fit;
  }
  fit.omega0 = fit.whole;
  return fit;
}

MeanWavenumber mean_wavenumber(const DispersionImage& image, double cutoff_factor) {
  MeanWavenumber out;
  double total = 0.0;
  for (double a : image.amplitude) total += a;
  out.cutoff = cutoff_factor * total / static_cast<double>(image.amplitude.size());
  for (std::size_t r = image.frequency.size() / 2; r < image.frequency.size(); ++r) {
    double weight = 0.0, moment = 0.0;
    for (std::size_t c = 0; c < image.wavenumber.size(); ++c) {
      const double a = image.at(r, c);
      if (image.wavenumber[c] <= 0.0 || a <= out.cutoff) continue;
      weight += a;
      moment += a * image.wavenumber[c];
    }
    out.frequency.push_back(image.frequency[r]);
    out.wavenumber.push_back(weight > 0.0 ? moment / weight : kNaN);
  }
  return out;
}

std::vector<std::pair<double, double>> band_gaps(const MeanWavenumber& mean) {
  std::vector<std::pair<double, double>> gaps;
  const std::size_t n = mean.frequency.size();
  std::size_t first = n, last = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isnan(mean.wavenumber[i])) {
      if (first == n) first = i;
      last = i;
    }
  for (std::size_t i = first; i < last; ++i) {
    if (!std::isnan(mean.wavenumber[i])) continue;
    std::size_t j = i;
    while (j + 1 < last && std::isnan(mean.wavenumber[j + 1])) ++j;
    gaps.emplace_back(mean.frequency[i], mean.frequency[j]);
    i = j;
  }
  return gaps;
}

}  // namespace granwave
