// Fourier magnitudes of synthetic layer signals with known spectra.
#include "granwave/analysis/fourier_magnitudes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace granwave {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(FourierMagnitudes, Axes) {
  const auto f = signal_frequencies(8, 0.5);
  ASSERT_EQ(f.size(), 5u);
  EXPECT_DOUBLE_EQ(f[1], 0.25);
  EXPECT_DOUBLE_EQ(f[4], 1.0);
  const auto k = signal_wavenumbers(4, 2.0);
  ASSERT_EQ(k.size(), 4u);
  EXPECT_DOUBLE_EQ(k[0], -2.0 * kPi * 2 / 8.0);
  EXPECT_DOUBLE_EQ(k[2], 0.0);
  EXPECT_DOUBLE_EQ(k[3], 2.0 * kPi / 8.0);
}

TEST(FourierMagnitudes, SineOfWholeCyclesPeaksInItsBin) {
  const int samples = 64, layers = 3, cycles = 5;
  const double dt = 1e-6, amplitude = 2.0;
  std::vector<double> x(samples * layers);
  for (int t = 0; t < samples; ++t)
    for (int l = 0; l < layers; ++l)
      x[t * layers + l] = (l + 1) * amplitude * std::sin(2 * kPi * cycles * t / samples);
  const auto m = time_fourier_magnitude(x, samples, layers, dt);
  ASSERT_EQ(m.size(), std::size_t(samples / 2 + 1) * layers);
  for (int l = 0; l < layers; ++l)
    for (int j = 0; j <= samples / 2; ++j) {
      const double expected = j == cycles ? dt * samples / 2 * (l + 1) * amplitude : 0.0;
      EXPECT_NEAR(m[j * layers + l], expected, 1e-12 * dt * samples) << "j " << j;
    }
}

// cos(k z - w t) travels towards +z: its energy must sit at k > 0, and the opposite wave
// at k < 0.
TEST(FourierMagnitudes, TravellingWavesLandOnTheSideOfTheirDirection) {
  const int samples = 32, layers = 16, cycles = 3, wavelengths = 2;
  const double dt = 1e-6, dz = 1e-3;
  for (int direction : {+1, -1}) {
    std::vector<double> x(samples * layers);
    for (int t = 0; t < samples; ++t)
      for (int l = 0; l < layers; ++l)
        x[t * layers + l] = std::cos(direction * 2 * kPi * wavelengths * l / layers -
                                     2 * kPi * cycles * t / samples);
    const auto m = space_time_fourier_magnitude(x, samples, layers, dt, dz);
    const auto k = signal_wavenumbers(layers, dz);
    const int q_peak = layers / 2 + direction * wavelengths;
    EXPECT_NEAR(k[q_peak], direction * 2 * kPi * wavelengths / (layers * dz), 1e-9);
    for (int j = 0; j <= samples / 2; ++j)
      for (int q = 0; q < layers; ++q) {
        const double expected = (j == cycles && q == q_peak) ? dt * dz * samples * layers / 2.0 : 0;
        EXPECT_NEAR(m[j * layers + q], expected, 1e-12 * dt * dz * samples * layers)
            << "direction " << direction << " j " << j << " q " << q;
      }
  }
}

TEST(FourierMagnitudes, RejectsAWrongShape) {
  std::vector<double> x(10);
  EXPECT_THROW(time_fourier_magnitude(x, 3, 3, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace granwave
