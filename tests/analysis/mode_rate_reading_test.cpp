// The thesis's reading of the transfer rates, b^i_j = A~(kappa_j, t) / t^2 at one sample
// (its Fig. 5.14: t = 10 steps), on synthetic scaled amplitudes with known rates.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "granwave/analysis/mode_rates.hpp"

namespace granwave::analysis {
namespace {

constexpr double kCHat = 3.4e4;  // s^-2
constexpr double kDt = 2e-7;     // s
constexpr std::size_t kBands = 100;

// A~(kappa_j) = c_hat kappa_i kappa_j t^2 g(t) for j != i and 1 minus their sum for the
// inserted band, sampled every step; g = 1 is the pure early-time law.
ModeSpectra run(int inserted, std::size_t samples, const std::function<double(double)>& g) {
  ModeSpectra s;
  s.inserted = {inserted};
  s.bands = kBands;
  for (std::size_t n = 0; n < samples; ++n) {
    const double t = kDt * static_cast<double>(n);
    s.time.push_back(t);
    double lost = 0.0;
    for (std::size_t band = 0; band < kBands; ++band) {
      const int kappa = static_cast<int>(band) + 1;
      const double a = kappa == inserted ? 0.0 : kCHat * inserted * kappa * t * t * g(t);
      lost += a;
      s.scaled.push_back(a);
    }
    s.scaled[n * kBands + inserted - 1] = 1.0 - lost;
  }
  return s;
}

double c_hat_of(const std::function<TransferRates(int)>& rates) {
  std::vector<TransferRates> all;
  for (int m : {1, 5, 10, 20, 50, 75, 100}) all.push_back(rates(m));
  return fit_linear_growth(all).c_hat.rate;
}

TEST(ModeRateReading, PureT2GrowthReadsTheRatesAtAnySample) {
  const auto flat = [](double) { return 1.0; };
  for (std::size_t sample : {1u, 10u, 50u}) {
    const TransferRates r = read_transfer_rates(run(20, 60, flat), 20, sample);
    EXPECT_NEAR(r.into[9].rate, kCHat * 20 * 10, 1e-9 * kCHat * 200) << sample;
    EXPECT_EQ(r.into[9].standard_error, 0.0);
    EXPECT_EQ(r.into[19].rate, 0.0);  // the inserted band itself
    EXPECT_NEAR(r.decay.rate, r.sum_into, 1e-9 * r.sum_into);
    EXPECT_NEAR(r.c_i.rate, kCHat * 20, 1e-9 * kCHat * 20);
  }
  const double read = c_hat_of([&](int m) { return read_transfer_rates(run(m, 60, flat), m, 10); });
  EXPECT_NEAR(read, kCHat, 1e-9 * kCHat);
}

TEST(ModeRateReading, EarlyReadingKeepsTheRateWhereTheGrowthBendsOver) {
  // The growth bends over on a time scale of 30 steps, as the short waves' does once
  // omega t approaches 1: the fit over 1..50 then falls well below c_hat, the reading at
  // step 10 stays near it.
  const double tau = 30 * kDt;
  const auto bent = [=](double t) { return 1.0 / (1.0 + (t / tau) * (t / tau)); };
  const double read = c_hat_of([&](int m) { return read_transfer_rates(run(m, 60, bent), m, 10); });
  const double fit = c_hat_of([&](int m) {
    return fit_transfer_rates(run(m, 60, bent), m, {1, 50});
  });
  EXPECT_NEAR(read, kCHat / (1.0 + 1.0 / 9.0), 1e-9 * kCHat);  // g at t = 10 steps
  EXPECT_LT(fit, 0.6 * kCHat);
  EXPECT_GT(read, 0.85 * kCHat);
}

TEST(ModeRateReading, SamplesOutsideTheRecordAreRefused) {
  const ModeSpectra s = run(10, 20, [](double) { return 1.0; });
  for (std::size_t sample : {0u, 20u}) {
    try {
      read_transfer_rates(s, 10, sample);
      ADD_FAILURE() << "sample " << sample << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("sample " + std::to_string(sample)), std::string::npos)
          << e.what();
    }
  }
  EXPECT_THROW(read_transfer_rates(s, 11, 5), std::invalid_argument);  // not the inserted mode
}

}  // namespace
}  // namespace granwave::analysis
