// ExactSum against hand-computed exact sums, IEEE rounding cases and order independence.
#include "granwave/core/exact_sum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <initializer_list>
#include <random>
#include <vector>

namespace granwave {
namespace {

double exact(std::initializer_list<double> values) {
  ExactSum s;
  for (double v : values) s.add(v);
  return s.round();
}

TEST(ExactSum, CancellationThatNaiveSummationLoses) {
  // 1e16 + 1 rounds back to 1e16 in double arithmetic; the exact sum keeps the 1.
  EXPECT_EQ(exact({1e16, 1.0, -1e16}), 1.0);
  EXPECT_EQ(exact({1.0, 1e100, 1.0, -1e100}), 2.0);
  EXPECT_EQ(exact({}), 0.0);
  EXPECT_EQ(exact({3.5, -3.5}), 0.0);
}

TEST(ExactSum, TenTimesOneTenthByHand) {
  // The double nearest 0.1 is 0.1 + 5.55e-18; ten of them are exactly 1 + 5.55e-17, whose
  // nearest double is 1.0 (the gap above 1 is 2.2e-16). Summed in order they give
  // 0.9999999999999999.
  ExactSum s;
  double naive = 0.0;
  for (int k = 0; k < 10; ++k) {
    s.add(0.1);
    naive += 0.1;
  }
  EXPECT_NE(naive, 1.0);
  EXPECT_EQ(s.round(), 1.0);
}

TEST(ExactSum, RoundsToNearestTiesToEven) {
  const double ulp = std::ldexp(1.0, -52), half = std::ldexp(1.0, -53);
  const double tiny = std::ldexp(1.0, -1074);
  EXPECT_EQ(exact({1.0, half}), 1.0);                    // tie, 1 is even
  EXPECT_EQ(exact({1.0, half, tiny}), 1.0 + ulp);        // just above the tie
  EXPECT_EQ(exact({1.0, half, -tiny}), 1.0);             // just below it
  EXPECT_EQ(exact({1.0 + ulp, half}), 1.0 + 2 * ulp);    // tie, odd mantissa goes up
  EXPECT_EQ(exact({-1.0, -half, -tiny}), -(1.0 + ulp));  // the same for negative sums
  EXPECT_EQ(exact({1.0, 0.75 * ulp}), 1.0 + ulp);        // more than half
}

TEST(ExactSum, SubnormalsAndTheLargestDoubles) {
  const double tiny = std::ldexp(1.0, -1074);
  EXPECT_EQ(exact({tiny, tiny}), std::ldexp(1.0, -1073));
  EXPECT_EQ(exact({DBL_MIN, -tiny}), DBL_MIN - tiny);  // a subnormal result, exact
  EXPECT_EQ(exact({DBL_MAX, DBL_MAX, -DBL_MAX}), DBL_MAX);
  EXPECT_EQ(exact({DBL_MAX, DBL_MAX}), HUGE_VAL);
  EXPECT_EQ(exact({-DBL_MAX, -DBL_MAX}), -HUGE_VAL);
  EXPECT_EQ(exact({DBL_MAX, tiny, -DBL_MAX}), tiny);
}

TEST(ExactSum, NonFiniteTermsActAsInIeeeAddition) {
  EXPECT_EQ(exact({1.0, INFINITY}), INFINITY);
  EXPECT_EQ(exact({-INFINITY, 5.0}), -INFINITY);
  EXPECT_TRUE(std::isnan(exact({INFINITY, -INFINITY})));
  EXPECT_TRUE(std::isnan(exact({1.0, NAN})));
}

std::vector<double> mixed_values(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-60, 60);
  std::vector<double> v(n);
  for (double& x : v) x = std::ldexp(mantissa(rng), exponent(rng));
  return v;
}

TEST(ExactSum, SameWordsAndResultInAnyOrderAndSplit) {
  std::vector<double> values = mixed_values(20000, 7);
  ExactSum forward;
  for (double v : values) forward.add(v);
  forward.normalize();

  std::mt19937_64 rng(11);
  std::shuffle(values.begin(), values.end(), rng);
  // Four partial sums combined word by word, as MPI_SUM over four ranks would.
  ExactSum parts[4];
  for (std::size_t i = 0; i < values.size(); ++i) parts[i % 4].add(values[i]);
  ExactSum combined;
  for (ExactSum& part : parts) {
    part.normalize();
    for (int w = 0; w < ExactSum::kWords; ++w) combined.words()[w] += part.words()[w];
  }
  combined.normalize();
  EXPECT_TRUE(std::equal(forward.words().begin(), forward.words().end(), combined.words().begin()));
  EXPECT_EQ(forward.round(), combined.round());

  // And the result is the sum to within rounding (long double gives 64 bits here).
  long double reference = 0.0L;
  std::sort(values.begin(), values.end(),
            [](double a, double b) { return std::abs(a) < std::abs(b); });
  for (double v : values) reference += v;
  EXPECT_NEAR(forward.round(), static_cast<double>(reference), 1e-12 * std::abs(forward.round()));
}

TEST(ExactSum, ManyAdditionsKeepTheWordsInRange) {
  // Carries happen inside add() long before a word could overflow; check a long run of
  // equal terms whose exact sum is known.
  ExactSum s;
  const long n = 3'000'000;
  for (long k = 0; k < n; ++k) s.add(0.5);
  EXPECT_EQ(s.round(), 0.5 * n);
  for (long k = 0; k < n; ++k) s.add(-0.25);
  EXPECT_EQ(s.round(), 0.25 * n);
}

}  // namespace
}  // namespace granwave
