// Histogram, peaks and the dispersion fit of eqs. 5.17-5.18 on synthetic inputs.
#include "granwave/eigen/mode_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace granwave {
namespace {

TEST(ModeAnalysis, FrequencyAndEigenvalueAreInverse) {
  EXPECT_NEAR(frequency_of_eigenvalue(eigenvalue_of_frequency(35000.0)), 35000.0, 1e-9);
  EXPECT_EQ(frequency_of_eigenvalue(-1e-3), 0.0);
}

TEST(ModeAnalysis, HistogramAndLargestPeaks) {
  const std::vector<double> f{0.5, 1.5, 1.6, 1.7, 3.2, 3.4, 5.0, 9.99, 10.0};
  const std::vector<double> counts = histogram(f, 0.0, 10.0, 10);
  EXPECT_EQ(counts, (std::vector<double>{1, 3, 0, 2, 0, 1, 0, 0, 0, 2}));
  EXPECT_EQ(largest_peaks(counts, 0.0, 10.0, 2), (std::vector<double>{1.5, 3.5}));
  EXPECT_EQ(largest_peaks(counts, 0.0, 10.0, 9).size(), 4u);
}

TEST(ModeAnalysis, DispersionFitRecoversAmplitudeAndWavenumber) {
  const double length = 0.2;
  std::vector<double> z, wave;
  for (int i = 0; i < 400; ++i) {
    z.push_back((i + 0.3) * length / 400);
    const double phase = 2.0 * std::numbers::pi * 7 * z.back() / length;
    wave.push_back(0.3 * std::cos(phase) - 0.4 * std::sin(phase));
  }
  const DispersionFitter fitter(z, length, 20);
  std::vector<double> r(20);
  fitter.fit(wave, r);
  for (int w = 0; w < 20; ++w) EXPECT_NEAR(r[w], w + 1 == 7 ? 0.5 : 0.0, 1e-12) << w + 1;
}

TEST(ModeAnalysis, DispersionFitOnLayerPositionsAtTheNyquistNumber) {
  // Layers at z = l L/8: the sine of N = 4 vanishes on every one, the cosine alternates.
  std::vector<double> z, wave;
  for (int l = 0; l < 8; ++l) {
    z.push_back(l / 8.0);
    wave.push_back(l % 2 ? -2.0 : 2.0);
  }
  const DispersionFitter fitter(z, 1.0, 4);
  std::vector<double> r(4);
  fitter.fit(wave, r);
  EXPECT_NEAR(r[3], 2.0, 1e-12);
  EXPECT_NEAR(r[0], 0.0, 1e-12);
}

TEST(ModeAnalysis, DispersionFitIsNotAmplifiedNearTheNyquistNumber) {
  // Particles slightly off the layer centres (a relaxed packing): the cosine of N = L/2
  // is almost zero on all of them; a mode with no such component must not get a large R.
  std::vector<double> z, wave;
  for (int l = 0; l < 200; ++l) {
    z.push_back((l + 0.5) / 200.0 + 1e-6 * std::sin(3.1 * l));
    wave.push_back((l % 2 ? -1.0 : 1.0) + 1e-3 * std::cos(1.7 * l));
  }
  const DispersionFitter fitter(z, 1.0, 100);
  std::vector<double> r(100);
  fitter.fit(wave, r);
  EXPECT_NEAR(r[99], 1.0, 1e-2);
}

}  // namespace
}  // namespace granwave
