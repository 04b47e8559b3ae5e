// Mode-number spectra of synthetic standing and travelling waves with known answers.
#include "granwave/analysis/mode_spectra.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace granwave::analysis {
namespace {

constexpr double kPi = std::numbers::pi;

// x(t, l) = sum of a_m sin(2 pi kappa_m (l + phase) / L) cos(2 pi f_m t dt).
struct Mode {
  int kappa;
  double amplitude, frequency;
};
std::vector<double> standing_waves(int samples, int layers, double dt, double phase,
                                   const std::vector<Mode>& modes) {
  std::vector<double> x(static_cast<std::size_t>(samples) * layers, 0.0);
  for (int t = 0; t < samples; ++t)
    for (int l = 0; l < layers; ++l)
      for (const Mode& m : modes)
        x[t * layers + l] += m.amplitude * std::sin(2 * kPi * m.kappa * (l + phase) / layers) *
                             std::cos(2 * kPi * m.frequency * t * dt);
  return x;
}

TEST(ModeSpectra, BandsAreHalfTheLayers) {
  EXPECT_EQ(mode_bands(200), 100);
  EXPECT_EQ(mode_bands(21), 10);
}

TEST(ModeSpectra, AmplitudeOfASineIsItsAmplitudeWhateverItsPhase) {
  const int layers = 40;
  for (double phase : {0.0, 0.5, 0.3}) {
    const auto x = standing_waves(1, layers, 1.0, phase, {{3, 0.7, 0.0}, {11, -0.2, 0.0}});
    const auto a = mode_amplitudes(x, 1, layers);
    ASSERT_EQ(a.size(), 20u);
    for (int kappa = 1; kappa <= 20; ++kappa) {
      const double expected = kappa == 3 ? 0.7 : kappa == 11 ? 0.2 : 0.0;
      EXPECT_NEAR(a[kappa - 1], expected, 1e-14) << "kappa " << kappa << " phase " << phase;
    }
  }
}

TEST(ModeSpectra, AlternatingProfileIsTheLastBandWithItsAmplitude) {
  const int layers = 8;
  std::vector<double> x(layers);
  for (int l = 0; l < layers; ++l) x[l] = (l % 2 == 0 ? 1.0 : -1.0) * 0.25 + 3.0;
  const auto c = mode_coefficients(x, 1, layers);
  ASSERT_EQ(c.size(), 5u);
  EXPECT_NEAR(c[0].real(), 3.0, 1e-14);  // the mean
  EXPECT_NEAR(std::abs(c[4]), 0.25, 1e-14);
  const auto a = mode_amplitudes(x, 1, layers);
  for (int kappa = 1; kappa < 4; ++kappa) EXPECT_NEAR(a[kappa - 1], 0.0, 1e-14);
  EXPECT_NEAR(a[3], 0.25, 1e-14);
}

TEST(ModeSpectra, ScaledAmplitudesSumToOne) {
  const std::vector<double> a = {1.0, 3.0, 0.0, 0.0, 2.0, 2.0};
  const auto s = scaled_mode_amplitudes(a, 3, 2);
  EXPECT_DOUBLE_EQ(s[0], 0.25);
  EXPECT_DOUBLE_EQ(s[1], 0.75);
  EXPECT_EQ(s[2], 0.0);  // an empty sample stays empty
  EXPECT_EQ(s[3], 0.0);
  EXPECT_DOUBLE_EQ(s[4], 0.5);
  EXPECT_THROW(scaled_mode_amplitudes(a, 2, 2), std::invalid_argument);
}

TEST(ModeSpectra, BreathingAmplitudeAndSignedAmplitude) {
  const int samples = 400, layers = 50, kappa = 7;
  const double dt = 1e-6, f0 = 12.5e3;  // 5 periods over the samples
  const auto x = standing_waves(samples, layers, dt, 0.5, {{kappa, 0.01, f0}});
  const auto c = mode_coefficients(x, samples, layers);
  const auto a = mode_amplitudes(x, samples, layers);
  const auto p = in_phase_amplitude(c, samples, mode_bands(layers), kappa);
  std::vector<double> t(samples);
  for (int s = 0; s < samples; ++s) {
    t[s] = s * dt;
    const double expected = 0.01 * std::cos(2 * kPi * f0 * t[s]);
    EXPECT_NEAR(p[s], expected, 1e-15);
    EXPECT_NEAR(a[s * 25 + kappa - 1], std::abs(expected), 1e-15);
  }
  EXPECT_NEAR(oscillation_frequency(t, p), f0, 1e-6 * f0);
  EXPECT_TRUE(in_phase_amplitude(c, samples, mode_bands(layers), kappa + 1).empty());
  EXPECT_THROW(in_phase_amplitude(c, samples, mode_bands(layers), 26), std::invalid_argument);
  // A displacement-like signal, zero at t = 0, takes the phase of its largest sample.
  const auto u = standing_waves(samples, layers, dt, 0.5, {{kappa, 0.01, 0.0}});
  std::vector<double> shifted(u.size());
  for (int s = 0; s < samples; ++s)
    for (int l = 0; l < layers; ++l)
      shifted[s * layers + l] = u[s * layers + l] * std::sin(2 * kPi * f0 * s * dt);
  const auto q =
      in_phase_amplitude(mode_coefficients(shifted, samples, layers), samples, 25, kappa);
  ASSERT_EQ(q.size(), std::size_t(samples));
  for (int s = 0; s < samples; s += 7)
    EXPECT_NEAR(std::abs(q[s]), std::abs(0.01 * std::sin(2 * kPi * f0 * s * dt)), 1e-15);
}

TEST(ModeSpectra, OscillationFrequencyFromCrossings) {
  // 3.3 periods of a shifted cosine, sampled 20 times per period.
  std::vector<double> t, x;
  const double f = 1234.5, dt = 1.0 / (20 * f);
  for (int s = 0; s < 66; ++s) {
    t.push_back(s * dt);
    x.push_back(std::cos(2 * kPi * f * s * dt + 0.3));
  }
  EXPECT_NEAR(oscillation_frequency(t, x), f, 2e-3 * f);
  // A signal that touches zero without crossing it, and one that never changes sign.
  EXPECT_TRUE(std::isnan(oscillation_frequency(std::vector<double>{0, 1, 2, 3, 4},
                                               std::vector<double>{1, 0, 1, 0, 1})));
  EXPECT_TRUE(std::isnan(
      oscillation_frequency(std::vector<double>{0, 1, 2}, std::vector<double>{1, 2, 1})));
  // Exact zeros between opposite signs count once each.
  EXPECT_NEAR(oscillation_frequency(std::vector<double>{0, 1, 2, 3, 4},
                                    std::vector<double>{1, 0, -1, 0, 1}),
              0.25, 1e-15);
}

TEST(ModeSpectra, FrequencyImagePeaksAtTheModeAndItsFrequency) {
  const int samples = 64, layers = 16;
  const double dt = 2e-6;
  const double f_a = 5 / (samples * dt), f_b = 9 / (samples * dt);
  const auto x = standing_waves(samples, layers, dt, 0.5, {{3, 2.0, f_a}, {8, 0.5, f_b}});
  const auto image = mode_frequency_image(x, samples, layers, dt);
  ASSERT_EQ(image.size(), std::size_t(samples / 2 + 1) * 8);
  for (int j = 0; j <= samples / 2; ++j)
    for (int kappa = 1; kappa <= 8; ++kappa) {
      double expected = 0.0;
      if (j == 5 && kappa == 3) expected = dt * samples * 2.0 / std::sqrt(2.0);
      if (j == 9 && kappa == 8) expected = dt * samples * 0.5 / std::sqrt(2.0);
      EXPECT_NEAR(image[j * 8 + kappa - 1], expected, 1e-12 * dt * samples)
          << "j " << j << " kappa " << kappa;
    }
}

TEST(ModeSpectra, TravellingWaveImageHasItsFullAmplitude) {
  const int samples = 32, layers = 10, kappa = 2, cycles = 3;
  const double dt = 1e-6;
  std::vector<double> x(samples * layers);
  for (int t = 0; t < samples; ++t)
    for (int l = 0; l < layers; ++l)
      x[t * layers + l] =
          0.3 * std::cos(2 * kPi * kappa * l / layers - 2 * kPi * cycles * t / samples);
  const auto image = mode_frequency_image(x, samples, layers, dt);
  EXPECT_NEAR(image[cycles * 5 + kappa - 1], dt * samples * 0.3, 1e-12 * dt * samples);
}

}  // namespace
}  // namespace granwave::analysis
