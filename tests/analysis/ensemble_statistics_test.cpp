// Element-wise mean and standard error over realizations.
#include "granwave/analysis/ensemble_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace granwave {
namespace {

TEST(EnsembleStatistics, MeanAndStandardErrorOfTheMean) {
  const std::vector<double> a = {1.0, 10.0}, b = {3.0, 10.0}, c = {5.0, 13.0};
  const std::vector<std::span<const double>> series = {a, b, c};
  const MeanAndError s = mean_and_standard_error(series);
  EXPECT_DOUBLE_EQ(s.mean[0], 3.0);
  EXPECT_DOUBLE_EQ(s.mean[1], 11.0);
  // sample standard deviations 2 and sqrt(3), over sqrt(3)
  EXPECT_NEAR(s.standard_error[0], 2.0 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(s.standard_error[1], 1.0, 1e-15);
}

TEST(EnsembleStatistics, OneSeriesHasNoError) {
  const std::vector<double> a = {2.0, -1.0};
  const std::vector<std::span<const double>> series = {a};
  const MeanAndError s = mean_and_standard_error(series);
  EXPECT_EQ(s.mean, a);
  EXPECT_EQ(s.standard_error, std::vector<double>(2, 0.0));
}

TEST(EnsembleStatistics, RefusesNoneOrRaggedSeries) {
  EXPECT_THROW(mean_and_standard_error({}), std::invalid_argument);
  const std::vector<double> a = {1.0}, b = {1.0, 2.0};
  const std::vector<std::span<const double>> series = {a, b};
  EXPECT_THROW(mean_and_standard_error(series), std::invalid_argument);
}

}  // namespace
}  // namespace granwave
