// The spectral ratio technique on synthetic receivers with known wave number and Q.
#include "granwave/analysis/spectral_ratio.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace granwave {
namespace {

constexpr double kPi = std::numbers::pi;

// Signal at x of a plane wave made of the frequency bins 1..bins of an n-sample window:
// sum_j cos(omega_j t - k_j x) exp(-alpha_j x), with k = omega / v and
// alpha = omega / (2 Q v) (eq. 2.3, constant Q). Whole periods: no leakage.
std::vector<double> receiver(double x, double v, double q, std::size_t n, double dt,
                             std::size_t bins) {
  std::vector<double> s(n, 0.0);
  for (std::size_t j = 1; j <= bins; ++j) {
    const double omega = 2 * kPi * static_cast<double>(j) / (static_cast<double>(n) * dt);
    const double k = omega / v, alpha = q > 0 ? omega / (2 * q * v) : 0.0;
    const double amplitude = std::exp(-alpha * x) / static_cast<double>(j);
    for (std::size_t i = 0; i < n; ++i)
      s[i] += amplitude * std::cos(omega * static_cast<double>(i) * dt - k * x);
  }
  return s;
}

TEST(SpectralRatio, AttenuatedWaveGivesItsQAndSpeed) {
  const std::size_t n = 1500, bins = 60;
  const double dt = 1e-6, v = 218.4, q = 20.0, x1 = 0.014, x2 = 0.042;
  SpectralRatioOptions options;
  options.noise_floor = 1e-6;
  const SpectralRatio r = spectral_ratio(receiver(x1, v, q, n, dt, bins),
                                         receiver(x2, v, q, n, dt, bins), dt, x2 - x1, options);
  ASSERT_EQ(r.frequency.size(), bins - 1);  // bins 2..60
  EXPECT_NEAR(r.frequency.front(), 2.0 / (n * dt), 1e-9);
  for (std::size_t i = 0; i < r.frequency.size(); ++i) {
    const double omega = 2 * kPi * r.frequency[i];
    EXPECT_NEAR(r.re_k[i], omega / v, 1e-9 * omega / v);
    EXPECT_NEAR(r.im_k[i], omega / (2 * q * v), 1e-9 * omega / v);
    EXPECT_NEAR(r.phase_velocity[i], v, 1e-8 * v);
    EXPECT_NEAR(r.group_velocity[i], v, 1e-6 * v);
    EXPECT_NEAR(r.inv_q[i], 1.0 / q, 1e-9);
  }
  EXPECT_NEAR(r.constant_q_velocity, v, 1e-8 * v);
  EXPECT_NEAR(r.constant_q_inv_q, 1.0 / q, 1e-8);
}

TEST(SpectralRatio, LosslessWaveHasNoAttenuationAndTheBandStopsAtTheNoiseFloor) {
  const std::size_t n = 1000, bins = 40;
  const double dt = 1e-6, v = 154.4, x1 = 0.01, x2 = 0.05;
  SpectralRatioOptions options;
  options.noise_floor = 0.03;  // amplitudes 1/j: bins above 33 fall below 3 % of bin 1
  const SpectralRatio r = spectral_ratio(receiver(x1, v, 0.0, n, dt, bins),
                                         receiver(x2, v, 0.0, n, dt, bins), dt, x2 - x1, options);
  ASSERT_FALSE(r.frequency.empty());
  EXPECT_NEAR(r.frequency.back(), 33.0 / (n * dt), 1e-6);
  for (double iq : r.inv_q) EXPECT_NEAR(iq, 0.0, 1e-9);
  // Delay x/v = 0.26 ms is 0.52 periods at the lowest band bin: the phase branch is found.
  for (double vp : r.phase_velocity) EXPECT_NEAR(vp, v, 1e-8 * v);
}

TEST(SpectralRatio, DispersiveBranchSeparatesPhaseAndGroupVelocity) {
  // omega = omega0 sin(k l0/2) sampled on frequency bins: Re k = (2/l0) asin(omega/omega0).
  const std::size_t n = 1200, bins = 40;
  const double dt = 1e-6, l0 = 1.4135e-3, omega0 = 3.09e5, x1 = 0.014, x2 = 0.042;
  std::vector<double> s1(n, 0.0), s2(n, 0.0);
  for (std::size_t j = 1; j <= bins; ++j) {
    const double omega = 2 * kPi * static_cast<double>(j) / (static_cast<double>(n) * dt);
    const double k = 2.0 / l0 * std::asin(omega / omega0);
    for (std::size_t i = 0; i < n; ++i) {
      s1[i] += std::cos(omega * static_cast<double>(i) * dt - k * x1);
      s2[i] += std::cos(omega * static_cast<double>(i) * dt - k * x2);
    }
  }
  SpectralRatioOptions options;
  options.noise_floor = 1e-3;
  const SpectralRatio r = spectral_ratio(s1, s2, dt, x2 - x1, options);
  ASSERT_EQ(r.frequency.size(), bins - 1);
  for (std::size_t i = 1; i + 1 < r.frequency.size(); ++i) {
    const double omega = 2 * kPi * r.frequency[i];
    const double k = 2.0 / l0 * std::asin(omega / omega0);
    EXPECT_NEAR(r.re_k[i], k, 1e-9 * k);
    EXPECT_NEAR(r.phase_velocity[i], omega / k, 1e-8 * omega / k);
    const double group = omega0 * l0 / 2 * std::cos(k * l0 / 2);
    EXPECT_NEAR(r.group_velocity[i], group, 2e-3 * group);
    EXPECT_LT(r.group_velocity[i], r.phase_velocity[i]);
  }
}

}  // namespace
}  // namespace granwave
