// FFT axis conventions and the sign convention of granwave/analysis/spectrum.hpp.
#include "granwave/analysis/spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace granwave {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(FftAxes, FrequenciesInFftOrderForEvenAndOddLengths) {
  const std::vector<double> even = fft_frequencies(4, 0.5);  // 1/(n dt) = 0.5
  ASSERT_EQ(even.size(), 4u);
  EXPECT_DOUBLE_EQ(even[0], 0.0);
  EXPECT_DOUBLE_EQ(even[1], 0.5);
  EXPECT_DOUBLE_EQ(even[2], -1.0);  // the Nyquist bin counts as negative, as in FFTW/numpy
  EXPECT_DOUBLE_EQ(even[3], -0.5);
  const std::vector<double> odd = fft_frequencies(5, 1.0);
  EXPECT_DOUBLE_EQ(odd[2], 0.4);
  EXPECT_DOUBLE_EQ(odd[3], -0.4);
}

TEST(FftAxes, CentredOrderPutsZeroInTheMiddle) {
  for (std::size_t n : {4u, 5u, 200u, 1219u}) {
    const std::vector<double> c = centred_frequencies(n, 1e-6);
    EXPECT_DOUBLE_EQ(c[n / 2], 0.0) << n;
    for (std::size_t i = 1; i < n; ++i) EXPECT_GT(c[i], c[i - 1]) << n;
    const std::vector<double> f = fft_frequencies(n, 1e-6);
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(c[i], f[fft_index_of_centred(i, n)]);
  }
  EXPECT_EQ(fft_index_of_centred(2, 4), 0u);
  EXPECT_EQ(fft_index_of_centred(0, 4), 2u);
  EXPECT_EQ(fft_index_of_centred(0, 5), 3u);
}

TEST(TimeSpectrum, PureToneLandsInItsBin) {
  const std::size_t n = 1000;
  const double dt = 1e-6;
  const int bin = 37;  // 37 kHz
  std::vector<double> s(n);
  for (std::size_t i = 0; i < n; ++i)
    s[i] = 2.0 * std::cos(2 * kPi * bin * static_cast<double>(i) / n);
  const std::vector<Complex> a = time_spectrum(s, dt);
  const std::vector<double> f = fft_frequencies(n, dt);
  std::size_t best = 0;
  for (std::size_t j = 0; j < positive_bins(n); ++j)
    if (std::abs(a[j]) > std::abs(a[best])) best = j;
  EXPECT_EQ(best, static_cast<std::size_t>(bin));
  EXPECT_NEAR(f[best], 37e3, 1e-9);
  // Scaled by dt: a cosine of amplitude 2 has |A| = n dt at its bin, nothing elsewhere.
  EXPECT_NEAR(std::abs(a[best]), n * dt, 1e-12);
  EXPECT_LT(std::abs(a[best + 1]), 1e-15);
  // Power spectra: the same bin, |A|^2.
  const std::vector<double> p = power_spectra(s, n, 1, dt);
  EXPECT_EQ(p.size(), positive_bins(n));
  EXPECT_NEAR(p[bin], (n * dt) * (n * dt), 1e-18);
}

TEST(TimeSpectrum, DelayGivesPositivePhase) {
  // s2(t) = s1(t - tau): A2 = A1 exp(+i omega tau).
  const std::size_t n = 512;
  const double dt = 1e-6;
  const int bin = 20, shift = 7;
  std::vector<double> s1(n), s2(n);
  for (std::size_t i = 0; i < n; ++i) {
    s1[i] = std::sin(2 * kPi * bin * static_cast<double>(i) / n);
    s2[i] = std::sin(2 * kPi * bin * (static_cast<double>(i) - shift) / n);
  }
  const Complex ratio = time_spectrum(s2, dt)[bin] / time_spectrum(s1, dt)[bin];
  EXPECT_NEAR(std::arg(ratio), 2 * kPi * bin * shift / n, 1e-9);
}

TEST(SpaceTimeAmplitude, WaveTowardsPlusZHasPositiveFrequencyAndWavenumber) {
  const std::size_t rows = 64, columns = 32;
  const double dt = 1e-6, dz = 1e-3;
  const int jf = 5, mk = 3;  // f = 5/(64 us), k = 3/(32 mm)
  std::vector<double> a(rows * columns);
  for (std::size_t t = 0; t < rows; ++t)
    for (std::size_t z = 0; z < columns; ++z)
      a[t * columns + z] = std::cos(
          2 * kPi * (static_cast<double>(mk * z) / columns - static_cast<double>(jf * t) / rows));
  const std::vector<double> image = space_time_amplitude(a, rows, columns, dt, dz);
  const std::vector<double> f = centred_frequencies(rows, dt);
  const std::vector<double> k = centred_frequencies(columns, dz);
  std::size_t best = 0;
  for (std::size_t i = 0; i < image.size(); ++i)
    if (f[i / columns] >= 0 && image[i] > image[best]) best = i;
  EXPECT_NEAR(f[best / columns], jf / (rows * dt), 1e-6);
  EXPECT_NEAR(k[best % columns], mk / (columns * dz), 1e-9);
  // Half the product of the lengths (a cosine splits over +-), times dt dz.
  EXPECT_NEAR(image[best], 0.5 * rows * columns * dt * dz, 1e-15);
  // The mirror (f > 0, k < 0) is empty: the wave does not move towards -z.
  const std::size_t mirror = (best / columns) * columns + (columns - best % columns);
  EXPECT_LT(image[mirror], 1e-18);
}

}  // namespace
}  // namespace granwave
