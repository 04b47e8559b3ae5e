#include "granwave/eigen/mode_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace granwave {

double frequency_of_eigenvalue(double eigenvalue) {
  return std::sqrt(std::max(eigenvalue, 0.0)) / (2.0 * std::numbers::pi);
}

double eigenvalue_of_frequency(double frequency_hz) {
  const double omega = 2.0 * std::numbers::pi * frequency_hz;
  return omega * omega;
}

std::vector<double> bin_edges(double lo, double hi, int bins) {
  std::vector<double> edges(bins + 1);
  for (int b = 0; b <= bins; ++b) edges[b] = lo + (hi - lo) * b / bins;
  return edges;
}

std::vector<double> histogram(std::span<const double> frequencies, double lo, double hi, int bins) {
  std::vector<double> counts(bins, 0.0);
  if (!(hi > lo)) return counts;
  for (double f : frequencies) {
    if (f < lo || f > hi) continue;
    const int b = std::min(bins - 1, static_cast<int>((f - lo) / (hi - lo) * bins));
    counts[b] += 1.0;
  }
  return counts;
}

std::vector<double> largest_peaks(std::span<const double> counts, double lo, double hi, int count) {
  const int bins = static_cast<int>(counts.size());
  std::vector<int> peaks;
  for (int b = 0; b < bins; ++b) {
    const double left = b > 0 ? counts[b - 1] : -1.0;
    const double right = b + 1 < bins ? counts[b + 1] : -1.0;
    if (counts[b] > 0.0 && counts[b] > left && counts[b] >= right) peaks.push_back(b);
  }
  std::stable_sort(peaks.begin(), peaks.end(), [&](int a, int b) { return counts[a] > counts[b]; });
  if (static_cast<int>(peaks.size()) > count) peaks.resize(count);
  std::vector<double> centres;
  for (int b : peaks) centres.push_back(lo + (hi - lo) * (b + 0.5) / bins);
  return centres;
}

double participation_ratio(std::span<const double> vector, std::span<const double> block_mass,
                           int block_size) {
  double sum = 0.0, sum_squares = 0.0;
  for (std::size_t b = 0; b < block_mass.size(); ++b) {
    const double* u = &vector[b * block_size];
    const double w = block_mass[b] * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    sum += w;
    sum_squares += w * w;
  }
  if (sum_squares == 0.0) return 0.0;
  return sum * sum / (static_cast<double>(block_mass.size()) * sum_squares);
}

DispersionFitter::DispersionFitter(std::span<const double> z, double length, int n_wavenumbers)
    : n_(n_wavenumbers), particles_(z.size()) {
  cos_.resize(n_ * particles_);
  sin_.resize(n_ * particles_);
  inverse_.resize(n_ * 3);
  for (int w = 0; w < n_; ++w) {
    double cc = 0.0, cs = 0.0, ss = 0.0;
    for (std::size_t i = 0; i < particles_; ++i) {
      const double phase = 2.0 * std::numbers::pi * (w + 1) * z[i] / length;
      const double c = std::cos(phase), s = std::sin(phase);
      cos_[w * particles_ + i] = c;
      sin_[w * particles_ + i] = s;
      cc += c * c;
      cs += c * s;
      ss += s * s;
    }
    // Near the Nyquist number one basis function (nearly) vanishes on every particle (the
    // cosine at N = L/2 on layer centres); fitting it would amplify noise by
    // 1/sqrt(its weight). When the normal equations are that ill-conditioned (smallest
    // over largest eigenvalue below 1e-2), only the dominant function is fitted.
    const double det = cc * ss - cs * cs, scale = cc + ss;
    double* inv = &inverse_[w * 3];
    const double root = std::sqrt(std::max(0.25 * scale * scale - det, 0.0));
    const double smallest = 0.5 * scale - root, largest = 0.5 * scale + root;
    if (smallest > 1e-2 * largest) {
      inv[0] = ss / det;
      inv[1] = -cs / det;
      inv[2] = cc / det;
    } else {
      inv[0] = cc >= ss ? 1.0 / cc : 0.0;
      inv[1] = 0.0;
      inv[2] = cc >= ss ? 0.0 : 1.0 / ss;
    }
  }
}

void DispersionFitter::fit(std::span<const double> component, std::span<double> amplitude) const {
  for (int w = 0; w < n_; ++w) {
    double ac = 0.0, as = 0.0;
    const double* c = &cos_[w * particles_];
    const double* s = &sin_[w * particles_];
    for (std::size_t i = 0; i < particles_; ++i) {
      ac += component[i] * c[i];
      as += component[i] * s[i];
    }
    const double* inv = &inverse_[w * 3];
    const double r1 = inv[0] * ac + inv[1] * as;
    const double r2 = inv[1] * ac + inv[2] * as;
    amplitude[w] = std::sqrt(r1 * r1 + r2 * r2);
  }
}

}  // namespace granwave
