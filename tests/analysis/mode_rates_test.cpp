// Early-time transfer-rate fits on synthetic scaled amplitudes with known rates
// b^i_j = c_hat kappa_i kappa_j (thesis eq. 5.5), with and without noise.
#include "granwave/analysis/mode_rates.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "granwave/analysis/master_equation.hpp"

namespace granwave::analysis {
namespace {

constexpr double kCHat = 3.4e4;  // s^-2
constexpr double kDt = 2e-7;     // s, the thesis's time step
constexpr std::size_t kBands = 100;
const std::vector<int> kThesisModes = {1, 2, 4, 5, 8, 10, 15, 20, 25, 33, 40, 50, 60, 75, 100};

// Standard normal deviates from the fully specified mt19937_64 by Box-Muller, so the
// synthetic noise is the same on every standard library.
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : engine_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2.0 * std::log(u1)), angle = 2.0 * std::numbers::pi * u2;
    spare_ = r * std::sin(angle);
    has_spare_ = true;
    return r * std::cos(angle);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

double decay_rate(int inserted) {
  const double s = kBands * (kBands + 1) / 2.0;
  return kCHat * inserted * (s - inserted);
}

// A~ of a mono-chromatic run sampled every time step: 1 - b^i t^2 in the inserted band,
// c_hat kappa_i kappa_j t^2 elsewhere, plus Gaussian noise of standard deviation `noise`.
ModeSpectra synthetic_run(int inserted, std::size_t samples, double noise, Gaussian* gauss) {
  ModeSpectra s;
  s.inserted = {inserted};
  s.bands = kBands;
  s.time.resize(samples);
  s.scaled.resize(samples * kBands);
  for (std::size_t n = 0; n < samples; ++n) {
    const double t = kDt * static_cast<double>(n), tau = t * t;
    s.time[n] = t;
    for (std::size_t band = 0; band < kBands; ++band) {
      const int kappa = static_cast<int>(band) + 1;
      const double clean =
          kappa == inserted ? 1.0 - decay_rate(inserted) * tau : kCHat * inserted * kappa * tau;
      s.scaled[n * kBands + band] = clean + (gauss && n > 0 ? noise * (*gauss)() : 0.0);
    }
  }
  return s;
}

TEST(ModeRates, ExactAmplitudesGiveBackTheirRates) {
  for (int inserted : {1, 10, 75}) {
    const TransferRates r = fit_transfer_rates(synthetic_run(inserted, 60, 0, nullptr), inserted);
    EXPECT_EQ(r.inserted, inserted);
    EXPECT_EQ(r.decay.samples, 50u);
    EXPECT_NEAR(r.decay.rate, decay_rate(inserted), 1e-9 * decay_rate(inserted));
    ASSERT_EQ(r.into.size(), kBands);
    EXPECT_EQ(r.into[inserted - 1].rate, 0.0);
    EXPECT_EQ(r.into[inserted - 1].samples, 0u);
    for (int kappa = 1; kappa <= static_cast<int>(kBands); ++kappa) {
      if (kappa == inserted) continue;
      const double truth = kCHat * inserted * kappa;
      EXPECT_NEAR(r.into[kappa - 1].rate, truth, 1e-9 * truth) << "kappa_j " << kappa;
      EXPECT_LE(r.into[kappa - 1].standard_error, 1e-9 * truth);
    }
    EXPECT_NEAR(r.sum_into, r.decay.rate, 1e-9 * r.decay.rate);  // b^i = sum_j b^i_j
    EXPECT_NEAR(r.c_i.rate, kCHat * inserted, 1e-9 * kCHat * inserted);
    EXPECT_EQ(r.c_i.samples, kBands - 1);
  }
}

TEST(ModeRates, ThesisModesGiveBackCHat) {
  std::vector<TransferRates> runs;
  for (int m : kThesisModes)
    runs.push_back(fit_transfer_rates(synthetic_run(m, 51, 0, nullptr), m));
  const LinearGrowth g = fit_linear_growth(runs);
  EXPECT_EQ(g.inserted, kThesisModes);
  ASSERT_EQ(g.c_i.size(), kThesisModes.size());
  EXPECT_NEAR(g.c_hat.rate, kCHat, 1e-9 * kCHat);
  EXPECT_EQ(g.c_hat.samples, kThesisModes.size());
}

TEST(ModeRates, NoisyRatesLieWithinTheirStandardErrors) {
  // sigma = 1e-4 on A~ gives se(b^i_j) = sigma / sqrt(sum t^4) ~ 3e5 s^-2, as large as the
  // smallest rates c_hat kappa_i kappa_j: the regime of the thesis's scattered Fig. 5.14.
  const double sigma = 1e-4;
  Gaussian gauss(20090101);
  double sum_t4 = 0;
  for (int n = 1; n <= 50; ++n) sum_t4 += std::pow(kDt * n, 4);
  const double expected_se = sigma / std::sqrt(sum_t4);
  std::vector<TransferRates> runs;
  int outside_three = 0, fits = 0;
  for (int m : kThesisModes) {
    const TransferRates r = fit_transfer_rates(synthetic_run(m, 51, sigma, &gauss), m);
    EXPECT_NEAR(r.decay.rate, decay_rate(m), 4 * r.decay.standard_error) << "b^" << m;
    for (int kappa = 1; kappa <= static_cast<int>(kBands); ++kappa) {
      if (kappa == m) continue;
      const RateFit& f = r.into[kappa - 1];
      EXPECT_NEAR(f.standard_error, expected_se, 0.45 * expected_se);  // chi, 49 dof
      outside_three += std::abs(f.rate - kCHat * m * kappa) > 3 * f.standard_error;
      ++fits;
    }
    EXPECT_NEAR(r.c_i.rate, kCHat * m, 4 * r.c_i.standard_error) << "c^" << m;
    EXPECT_LT(r.c_i.standard_error, 3e-2 * kCHat * m) << "c^" << m;
    runs.push_back(r);
  }
  EXPECT_LE(outside_three, fits / 100);  // 0.3 % expected beyond 3 se
  const LinearGrowth g = fit_linear_growth(runs);
  EXPECT_NEAR(g.c_hat.rate, kCHat, 4 * g.c_hat.standard_error);
  EXPECT_NEAR(g.c_hat.rate, kCHat, 1e-3 * kCHat);
  EXPECT_GT(g.c_hat.standard_error, 0.0);
}

// Fraction of repeated noisy fits whose error is within one and two standard errors.
struct Coverage {
  double one = 0, two = 0;
};

Coverage coverage(int repeats, const std::function<RateFit(Gaussian&)>& fit, double truth) {
  Gaussian gauss(7);
  Coverage c;
  for (int k = 0; k < repeats; ++k) {
    const RateFit f = fit(gauss);
    const double error = std::abs(f.rate - truth);
    c.one += (error <= f.standard_error) / static_cast<double>(repeats);
    c.two += (error <= 2 * f.standard_error) / static_cast<double>(repeats);
  }
  return c;
}

TEST(ModeRates, StandardErrorsCoverTheTruthAsOftenAsTheyShould) {
  // One growth fit, 50 samples: t-distribution with 49 degrees of freedom, 68 % within
  // 1 se and 95 % within 2 se. 2000 repeats: binomial spread 1 %.
  const double b = 3e8, sigma = 2e-3;
  const Coverage growth = coverage(
      2000,
      [&](Gaussian& g) {
        std::vector<double> t, a;
        for (int n = 1; n <= 50; ++n) {
          t.push_back(kDt * n);
          a.push_back(b * t.back() * t.back() + sigma * g());
        }
        return fit_growth_rate(t, a);
      },
      b);
  std::printf("growth fit: %.3f within 1 se, %.3f within 2 se\n", growth.one, growth.two);
  EXPECT_NEAR(growth.one, 0.68, 0.04);
  EXPECT_NEAR(growth.two, 0.95, 0.02);

  // c_hat over the 15 thesis modes (14 degrees of freedom: 67 % and 93 %), 1000 repeats
  // (binomial spread 1.5 % and 0.8 %); a 20-step window keeps the test quick and changes
  // nothing in the statistics.
  const Coverage c_hat = coverage(
      1000,
      [&](Gaussian& g) {
        std::vector<TransferRates> runs;
        for (int m : kThesisModes)
          runs.push_back(fit_transfer_rates(synthetic_run(m, 21, 1e-3, &g), m, {1, 20}));
        return fit_linear_growth(runs).c_hat;
      },
      kCHat);
  std::printf("c_hat fit: %.3f within 1 se, %.3f within 2 se\n", c_hat.one, c_hat.two);
  EXPECT_NEAR(c_hat.one, 0.67, 0.045);
  EXPECT_NEAR(c_hat.two, 0.93, 0.025);
}

TEST(ModeRates, OnlyTheWindowCounts) {
  ModeSpectra s = synthetic_run(10, 80, 0, nullptr);
  // Garbage at t = 0 and after step 50 must not matter with the default window ...
  for (std::size_t band = 0; band < kBands; ++band) {
    s.scaled[band] = 7.0;
    for (std::size_t n = 51; n < 80; ++n) s.scaled[n * kBands + band] = -3.0;
  }
  const TransferRates r = fit_transfer_rates(s, 10);
  EXPECT_NEAR(r.into[4].rate, kCHat * 50, 1e-9 * kCHat * 50);
  EXPECT_NEAR(r.decay.rate, decay_rate(10), 1e-9 * decay_rate(10));
  // ... but it does inside a window that reaches it, and the thesis's 5 <= t/dt <= 50 has
  // 46 samples.
  EXPECT_GT(std::abs(fit_transfer_rates(s, 10, {1, 51}).into[4].rate - kCHat * 50), 1e3);
  const TransferRates thesis = fit_transfer_rates(s, 10, {5, 50});
  EXPECT_EQ(thesis.decay.samples, 46u);
  EXPECT_NEAR(thesis.into[4].rate, kCHat * 50, 1e-9 * kCHat * 50);
}

TEST(ModeRates, FitsGoThroughTheOriginInTSquared) {
  // y = b t^2 + d: through the origin the fit is b + d sum(t^2) / sum(t^4), not b (which
  // a fit with an intercept would return), and not a fit in t.
  const double b = 4e8, d = 1e-3;
  std::vector<double> t, y, lost;
  double sx = 0, sxx = 0;
  for (int n = 1; n <= 50; ++n) {
    t.push_back(kDt * n);
    const double x = t.back() * t.back();
    y.push_back(b * x + d);
    lost.push_back(1.0 - (b * x + d));
    sx += x;
    sxx += x * x;
  }
  const double through_origin = b + d * sx / sxx;
  EXPECT_NEAR(fit_growth_rate(t, y).rate, through_origin, 1e-9 * through_origin);
  EXPECT_NEAR(fit_decay_rate(t, lost).rate, through_origin, 1e-9 * through_origin);
  EXPECT_GT(fit_growth_rate(t, y).standard_error, 0.0);
}

TEST(ModeRates, MasterEquationEarlyTimesHaveTheRatesItWasGiven) {
  // The two halves agree on the index convention: A~ from the master equation's own
  // solution at early times gives back into[j * B + i] as the rate from i into j. The
  // window ends at b^i tau = 1e-4, so the t^4 terms bias the rates by about that much.
  const std::size_t bands = 20;
  const double c = 2e4;
  const MasterEquationRates rates = linear_growth_rates(bands, c);
  const int inserted = 7;
  std::vector<double> q0(bands, 0.0);
  q0[inserted - 1] = 1.0;
  const double b_i = outflow_rates(rates)[inserted - 1];
  ModeSpectra s;
  s.inserted = {inserted};
  s.bands = bands;
  for (int n = 0; n <= 50; ++n) s.time.push_back(std::sqrt(1e-4 / b_i) * n / 50.0);
  std::vector<double> tau;
  for (double t : s.time) tau.push_back(t * t);
  s.scaled = solve_master_equation(rates, q0, tau);
  const TransferRates r = fit_transfer_rates(s, inserted);
  EXPECT_NEAR(r.decay.rate, b_i, 2e-4 * b_i);
  for (std::size_t j = 0; j < bands; ++j) {
    if (j == inserted - 1) continue;
    EXPECT_NEAR(r.into[j].rate, rates.into[j * bands + inserted - 1], 2e-4 * b_i);
  }
  EXPECT_NEAR(r.c_i.rate, c * inserted, 2e-4 * c * inserted);
}

void expect_invalid(const std::function<void()>& call, const std::string& part) {
  try {
    call();
    ADD_FAILURE() << "no exception, expected one mentioning '" << part << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(ModeRates, BadInputsAreRefusedWithAReason) {
  const std::vector<double> t = {1e-7, 2e-7}, y = {1e-3, 4e-3};
  expect_invalid([&] { fit_growth_rate(t, std::vector<double>{1.0}); }, "2 abscissae but 1");
  expect_invalid([&] { fit_growth_rate({t.data(), 1}, {y.data(), 1}); }, "at least 2 samples");
  expect_invalid([&] { fit_decay_rate(std::vector<double>{0, 0}, y); }, "every abscissa is zero");
  expect_invalid([&] { fit_growth_rate(t, std::vector<double>{1.0, NAN}); }, "y[1]");
  expect_invalid([&] { fit_decay_rate(std::vector<double>{INFINITY, 1}, y); }, "t[0]");

  const ModeSpectra good = synthetic_run(10, 51, 0, nullptr);
  expect_invalid([&] { fit_transfer_rates(good, 10, {1, 51}); }, "past the last sample (index 50)");
  expect_invalid([&] { fit_transfer_rates(good, 10, {9, 8}); }, "first = 9 is after last = 8");
  expect_invalid([&] { fit_transfer_rates(good, 11); }, "inserting mode 11");
  ModeSpectra bi = good;
  bi.inserted = {8, 10};
  expect_invalid([&] { fit_transfer_rates(bi, 10); }, "inserted modes are {8, 10}");
  ModeSpectra out_of_range = good;
  out_of_range.inserted = {101};
  expect_invalid([&] { fit_transfer_rates(out_of_range, 101); }, "not in 1..100");
  ModeSpectra short_scaled = good;
  short_scaled.scaled.pop_back();
  expect_invalid([&] { fit_transfer_rates(short_scaled, 10); }, "expected 51 samples x 100 bands");
  ModeSpectra two_bands = good;
  two_bands.bands = 2;
  expect_invalid([&] { fit_transfer_rates(two_bands, 1); }, "at least 3 bands");
  ModeSpectra backwards = good;
  backwards.time[20] = backwards.time[19];
  expect_invalid([&] { fit_transfer_rates(backwards, 10); }, "not increasing at sample 20");
  const TransferRates one = fit_transfer_rates(good, 10);
  expect_invalid([&] { fit_linear_growth(std::vector<TransferRates>{one}); }, "at least 2 runs");
}

}  // namespace
}  // namespace granwave::analysis
