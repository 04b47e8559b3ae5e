// Radius draws: the portable logarithm, the normal deviates, the truncated normal of the
// thesis's tablets (4.2: mean 5 um, std 0.7213 um, cut at 3 and 7.5 um) against the
// closed-form moments of a truncated normal, and the seeds.
#include "granwave/packing/radius_distribution.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "granwave/packing/fcc_bar.hpp"

namespace granwave {
namespace {

TEST(PortableLog, AgreesWithTheLibraryLogToAFewUlp) {
  EXPECT_EQ(portable_log(1.0), 0.0);
  for (double x : {1e-300, 1e-12, 0.1, 0.25, 0.5, 0.7071, 0.7072, 0.999999, 1.000001, 1.5, 2.0, 3.0,
                   10.0, 12345.678, 1e200}) {
    const double exact = std::log(x);
    EXPECT_NEAR(portable_log(x), exact, 4e-16 * std::abs(exact) + 1e-300) << "x = " << x;
  }
  // Across many mantissas, not only the hand-picked ones.
  for (int k = 1; k < 4000; ++k) {
    const double x = k * 1e-3;
    const double exact = std::log(x);
    ASSERT_NEAR(portable_log(x), exact, 4e-16 * std::abs(exact) + 3e-16) << "x = " << x;
  }
}

TEST(NormalDeviates, FirstDrawsOfSeedOneArePinned) {
  // The bits every platform must reproduce (computed once, here): a change of the
  // algorithm or of its arithmetic shows as a difference.
  NormalDeviates normal(1);
  // -0.0393999567541553, -0.3868317616210395, -0.2489478463351452, 0.6868236391793252
  const std::vector<std::uint64_t> expected = {0xbfa42c3b2b722170ULL, 0xbfd8c1da014dda08ULL,
                                               0xbfcfdd85e535a47aULL, 0x3fe5fa75918ca312ULL};
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(normal.next()), expected[k]) << "draw " << k;
}

// Sample mean, variance, fourth standardised moment and share within one standard deviation
// of 200 000 deviates, each within 5 standard errors of the standard normal's.
TEST(NormalDeviates, MomentsAreThoseOfTheStandardNormal) {
  constexpr int kDraws = 200000;
  NormalDeviates normal(7);
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  int within_one = 0;
  for (int k = 0; k < kDraws; ++k) {
    const double x = normal.next();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    within_one += std::abs(x) < 1.0;
  }
  const double n = kDraws, mean = sum / n, variance = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(variance, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum4 / n / (variance * variance), 3.0, 5.0 * std::sqrt(96.0 / n));
  const double p = std::erf(1.0 / std::numbers::sqrt2);  // 0.6827
  EXPECT_NEAR(within_one / n, p, 5.0 * std::sqrt(p * (1.0 - p) / n));
}

double normal_density(double x) {
  return std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
}
double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

struct TruncatedMoments {
  double mean, std_dev;
};

// The mean and standard deviation of a normal (mu, sigma) truncated to [lo, hi].
TruncatedMoments truncated_normal(double mu, double sigma, double lo, double hi) {
  const double a = (lo - mu) / sigma, b = (hi - mu) / sigma;
  const double z = normal_cdf(b) - normal_cdf(a);
  const double shift = (normal_density(a) - normal_density(b)) / z;
  const double spread = 1.0 + (a * normal_density(a) - b * normal_density(b)) / z - shift * shift;
  return {mu + sigma * shift, sigma * std::sqrt(spread)};
}

RadiusDistribution gaussian(double mean, double std_dev, double lo, double hi) {
  RadiusDistribution d;
  d.law = RadiusLaw::gaussian;
  d.mean = mean;
  d.std_dev = std_dev;
  d.min_radius = lo;
  d.max_radius = hi;
  return d;
}

std::vector<double> draws(const RadiusDistribution& d, std::uint64_t seed, int count) {
  RadiusSampler sampler(d, seed);
  std::vector<double> out(count);
  for (double& r : out) r = sampler.next();
  return out;
}

}  // namespace

// Names the case in test listings (the default prints its bytes).
void PrintTo(const RadiusDistribution& d, std::ostream* os) {
  *os << "mean " << d.mean << " std " << d.std_dev << " cut " << d.min_radius << "-"
      << d.max_radius;
}

namespace {

class TruncatedNormal : public ::testing::TestWithParam<RadiusDistribution> {};

// 200 000 radii: none outside the cut; mean and standard deviation within 5 standard
// errors (sigma/sqrt(n) and sigma/sqrt(2n)) of the truncated normal's closed form.
TEST_P(TruncatedNormal, MomentsMatchTheClosedFormAndNoRadiusLeavesTheCut) {
  const RadiusDistribution d = GetParam();
  constexpr int kDraws = 200000;
  const std::vector<double> radii = draws(d, 3, kDraws);
  double sum = 0.0, sum2 = 0.0, lo = radii[0], hi = radii[0];
  for (double r : radii) {
    sum += r;
    sum2 += r * r;
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  EXPECT_GE(lo, d.min_radius);
  EXPECT_LE(hi, d.max_radius);
  const double n = kDraws, mean = sum / n, std_dev = std::sqrt(sum2 / n - mean * mean);
  const TruncatedMoments expected = truncated_normal(d.mean, d.std_dev, d.min_radius, d.max_radius);
  EXPECT_NEAR(mean, expected.mean, 5.0 * expected.std_dev / std::sqrt(n));
  EXPECT_NEAR(std_dev, expected.std_dev, 5.0 * expected.std_dev / std::sqrt(2.0 * n));
}

INSTANTIATE_TEST_SUITE_P(
    Radii, TruncatedNormal,
    ::testing::Values(
        // Thesis 4.2: the cut removes 0.3 % of the normal and 1.4 % of its deviation.
        gaussian(5e-6, 0.7213e-6, 3e-6, 7.5e-6),
        // A cut at -1 and +2 deviations: mean +0.23 sigma, deviation 0.72 sigma.
        gaussian(1e-3, 0.2e-3, 0.8e-3, 1.4e-3)));

TEST(TruncatedNormal, ThesisCutNarrowsTheDeviationMeasurably) {
  // The moments test tells the cut apart from no cut: 0.7113 um against 0.7213 um is 9
  // standard errors of 200 000 draws.
  const TruncatedMoments thesis = truncated_normal(5e-6, 0.7213e-6, 3e-6, 7.5e-6);
  EXPECT_NEAR(thesis.std_dev, 0.7113e-6, 0.0005e-6);
  EXPECT_NEAR(thesis.mean, 5.0055e-6, 0.0005e-6);
}

TEST(RadiusSampler, SameSeedSameBitsOtherSeedOtherRadii) {
  const RadiusDistribution d = gaussian(5e-6, 0.7213e-6, 3e-6, 7.5e-6);
  const std::vector<double> a = draws(d, 11, 1000), b = draws(d, 11, 1000), c = draws(d, 12, 1000);
  int same = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a[k]), std::bit_cast<std::uint64_t>(b[k]));
    same += a[k] == c[k];
  }
  EXPECT_EQ(same, 0);
}

TEST(RadiusSampler, UniformRadiiAreTheFccBarsForTheSameSeed) {
  FccBarSpec spec;
  spec.layers = 4;
  spec.radius_half_width = 2e-6;
  spec.seed = 5;
  const Packing bar = build_fcc_bar(spec);
  RadiusDistribution d;
  d.law = RadiusLaw::uniform;
  d.mean = spec.radius;
  d.half_width = spec.radius_half_width;
  const std::vector<double> radii = draws(d, 5, static_cast<int>(bar.particles.size()));
  for (std::size_t i = 0; i < radii.size(); ++i) EXPECT_EQ(radii[i], bar.particles.radius[i]);
  EXPECT_EQ(d.largest(), 1e-3 + 2e-6);
}

TEST(RadiusSampler, FixedRadiusAndImpossibleCutsAreRefused) {
  RadiusDistribution fixed;
  fixed.mean = 2e-3;
  EXPECT_EQ(draws(fixed, 1, 3), std::vector<double>(3, 2e-3));
  EXPECT_EQ(fixed.largest(), 2e-3);
  EXPECT_THROW(RadiusSampler(gaussian(1e-3, 0.0, 0.5e-3, 1.5e-3), 1), std::invalid_argument);
  EXPECT_THROW(RadiusSampler(gaussian(1e-3, 1e-4, 1.1e-3, 1.5e-3), 1), std::invalid_argument);
  EXPECT_THROW(RadiusSampler(gaussian(1e-3, 1e-4, 0.5e-3, 0.9e-3), 1), std::invalid_argument);
  EXPECT_EQ(gaussian(1e-3, 1e-4, 0.5e-3, 1.5e-3).largest(), 1.5e-3);
}

}  // namespace
}  // namespace granwave
