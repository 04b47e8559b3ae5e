// The linear master equation (thesis eq. 5.2) against closed forms, its invariants and the
// two solution methods against each other.
#include "granwave/analysis/master_equation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace granwave::analysis {
namespace {

using Method = MasterEquationMethod;

constexpr double kCHat = 3.4e4;  // s^-2, thesis 5.2.4
constexpr std::size_t kBands = 100;

std::vector<double> start(std::size_t bands, std::vector<int> modes) {
  std::vector<double> q(bands, 0.0);
  for (int m : modes) q[static_cast<std::size_t>(m - 1)] = 1.0 / static_cast<double>(modes.size());
  return q;
}

// tau = t^2 for t from 0 to t_max in `samples` steps.
std::vector<double> taus(double t_max, std::size_t samples) {
  std::vector<double> tau(samples);
  for (std::size_t n = 0; n < samples; ++n) {
    const double t = t_max * static_cast<double>(n) / static_cast<double>(samples - 1);
    tau[n] = t * t;
  }
  return tau;
}

double band_sum(const std::vector<double>& q, std::size_t n, std::size_t bands) {
  double s = 0;
  for (std::size_t i = 0; i < bands; ++i) s += q[n * bands + i];
  return s;
}

TEST(MasterEquation, LinearGrowthRatesAreTheThesisLawWithTheirOutflows) {
  const MasterEquationRates r = linear_growth_rates(kBands, kCHat);
  ASSERT_EQ(r.bands, kBands);
  ASSERT_EQ(r.into.size(), kBands * kBands);
  EXPECT_DOUBLE_EQ(r.into[9 * kBands + 74], kCHat * 10 * 75);  // b^10_75
  for (std::size_t i = 0; i < kBands; ++i)
    for (std::size_t j = 0; j < kBands; ++j)
      EXPECT_EQ(r.into[i * kBands + j], r.into[j * kBands + i]);
  const std::vector<double> outflow = outflow_rates(r);
  const double s = kBands * (kBands + 1) / 2.0;
  for (std::size_t j = 0; j < kBands; ++j) {
    const double kappa = static_cast<double>(j + 1);
    EXPECT_NEAR(outflow[j], kCHat * kappa * (s - kappa), 1e-12 * outflow[j]);
  }
}

TEST(MasterEquation, TwoSymmetricBandsRelaxAsOneExponential) {
  const double rate = 2.5e8;  // s^-2 each way
  MasterEquationRates r{2, {0.0, rate, rate, 0.0}};
  const std::vector<double> tau = {0.0, 1e-10, 1e-9, 3e-9, 1e-8, 1e-6};
  for (Method m : {Method::symmetric_eigen, Method::uniformization}) {
    const std::vector<double> q = solve_master_equation(r, std::vector<double>{3.0, 0.0}, tau, m);
    for (std::size_t n = 0; n < tau.size(); ++n) {
      const double exact = 0.5 + 0.5 * std::exp(-2 * rate * tau[n]);
      EXPECT_NEAR(q[n * 2], exact, 1e-14) << "tau " << tau[n];
      EXPECT_NEAR(q[n * 2 + 1], 1 - exact, 1e-14) << "tau " << tau[n];
    }
  }
}

TEST(MasterEquation, TwoBandsWithUnequalRatesApproachTheirBalance) {
  // Band 0 gives to band 1 at a, band 1 gives back at b: q_0 -> b / (a + b).
  const double a = 3e8, b = 1e8;
  MasterEquationRates r{2, {0.0, b, a, 0.0}};  // into[1*2+0] = a (from 0 into 1)
  const std::vector<double> tau = {0.0, 2e-10, 1e-9, 4e-9, 2e-8, 1e-5, 1.0};
  const std::vector<double> q = solve_master_equation(r, std::vector<double>{1.0, 0.0}, tau);
  const double balance = b / (a + b);
  for (std::size_t n = 0; n < tau.size(); ++n) {
    const double exact = balance + (1 - balance) * std::exp(-(a + b) * tau[n]);
    EXPECT_NEAR(q[n * 2], exact, 1e-14) << "tau " << tau[n];
    EXPECT_NEAR(q[n * 2] + q[n * 2 + 1], 1.0, 1e-15);
  }
  EXPECT_THROW(
      solve_master_equation(r, std::vector<double>{1.0, 0.0}, tau, Method::symmetric_eigen),
      std::invalid_argument);
}

TEST(MasterEquation, ThreeBandCycleTurnsTheRightWay) {
  // 0 -> 1 -> 2 -> 0 at rate r (not symmetric, uniform limit): from q = e_0,
  // q_k = 1/3 + 2/3 exp(-3 r tau / 2) cos(2 pi k / 3 - sqrt(3) r tau / 2).
  const double rate = 1e8;
  MasterEquationRates r{3, std::vector<double>(9, 0.0)};
  r.into[1 * 3 + 0] = r.into[2 * 3 + 1] = r.into[0 * 3 + 2] = rate;
  std::vector<double> tau;
  for (int n = 0; n <= 40; ++n) tau.push_back(2.5e-9 * n);
  const std::vector<double> q = solve_master_equation(r, std::vector<double>{1, 0, 0}, tau);
  for (std::size_t n = 0; n < tau.size(); ++n)
    for (int k = 0; k < 3; ++k) {
      const double exact =
          1.0 / 3 + 2.0 / 3 * std::exp(-1.5 * rate * tau[n]) *
                        std::cos(2 * std::numbers::pi * k / 3 - std::sqrt(3.0) / 2 * rate * tau[n]);
      EXPECT_NEAR(q[n * 3 + k], exact, 1e-13) << "tau " << tau[n] << " band " << k;
    }
}

// Mono- and bi-chromatic starts of thesis Figs. 5.18 and 5.19.
const std::vector<std::vector<int>> kStarts = {{2}, {10}, {20}, {75}, {8, 10}, {10, 15}};

TEST(MasterEquation, ConservesEnergyAndRelaxesToUniformOverLongTimes) {
  const MasterEquationRates r = linear_growth_rates(kBands, kCHat);
  // t from 0 to 5 ms, then far beyond (t = 1 s and 1000 s).
  std::vector<double> tau = taus(5e-3, 500);
  tau.push_back(1.0);
  tau.push_back(1e6);
  for (const auto& modes : kStarts) {
    const std::vector<double> q = solve_master_equation(r, start(kBands, modes), tau);
    double worst_energy = 0, worst_negative = 0;
    for (std::size_t n = 0; n < tau.size(); ++n) {
      worst_energy = std::max(worst_energy, std::abs(band_sum(q, n, kBands) - 1.0));
      for (std::size_t i = 0; i < kBands; ++i)
        worst_negative = std::min(worst_negative, q[n * kBands + i]);
    }
    EXPECT_LE(worst_energy, 1e-12) << "modes " << modes[0];
    EXPECT_GE(worst_negative, -1e-14);                      // rounding around q = 0
    for (std::size_t n : {tau.size() - 3, tau.size() - 1})  // t = 5 ms and t = 1000 s
      for (std::size_t i = 0; i < kBands; ++i)
        EXPECT_NEAR(q[n * kBands + i], 1.0 / kBands, 1e-15) << "band " << i;
    // At t = 10 us the inserted modes still hold most of their energy, at 0.5 ms none.
    const std::size_t early = 1, late = 50;  // t = 10 us and 0.5 ms
    for (int m : modes) {
      EXPECT_GT(q[early * kBands + m - 1], 0.05 / static_cast<double>(modes.size()));
      EXPECT_NEAR(q[late * kBands + m - 1], 1.0 / kBands, 1e-9);
    }
  }
}

TEST(MasterEquation, EarlyTimesFollowTheTaylorSeriesOfTheGenerator) {
  const MasterEquationRates r = linear_growth_rates(kBands, kCHat);
  const std::vector<double> outflow = outflow_rates(r);
  auto apply = [&](const std::vector<double>& v) {
    std::vector<double> out(kBands, 0.0);
    for (std::size_t i = 0; i < kBands; ++i)
      for (std::size_t j = 0; j < kBands; ++j)
        out[i] += (i == j ? -outflow[j] : r.into[i * kBands + j]) * v[j];
    return out;
  };
  const std::vector<double> q0 = start(kBands, {8, 10});
  const std::vector<double> g1 = apply(q0), g2 = apply(g1), g3 = apply(g2);
  const double tau = 1e-13;  // ||G|| tau ~ 2e-3
  for (Method m : {Method::symmetric_eigen, Method::uniformization}) {
    const std::vector<double> q = solve_master_equation(r, q0, std::vector<double>{tau}, m);
    for (std::size_t i = 0; i < kBands; ++i) {
      const double taylor =
          q0[i] + tau * g1[i] + tau * tau / 2 * g2[i] + tau * tau * tau / 6 * g3[i];
      EXPECT_NEAR(q[i], taylor, 1e-12) << "band " << i;
    }
  }
}

TEST(MasterEquation, EigenAndUniformizationAgreeOnTheThesisCase) {
  const MasterEquationRates r = linear_growth_rates(kBands, kCHat);
  const std::vector<double> tau = taus(5e-3, 200);
  for (const auto& modes : {std::vector<int>{75}, std::vector<int>{10, 15}}) {
    const auto a = solve_master_equation(r, start(kBands, modes), tau, Method::symmetric_eigen);
    const auto b = solve_master_equation(r, start(kBands, modes), tau, Method::uniformization);
    double worst = 0;
    for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
    EXPECT_LE(worst, 1e-12) << "modes " << modes[0];
  }
}

TEST(MasterEquation, BandsThatDoNotExchangeKeepTheirOwnEnergy) {
  // {0, 1} and {2, 3} exchange only among themselves: each pair equalises on its own.
  MasterEquationRates r{4, std::vector<double>(16, 0.0)};
  r.into[0 * 4 + 1] = r.into[1 * 4 + 0] = 1e8;
  r.into[2 * 4 + 3] = r.into[3 * 4 + 2] = 4e8;
  const std::vector<double> q0 = {0.7, 0.0, 0.1, 0.2};
  const std::vector<double> tau = {1e-6, 1.0};
  for (Method m : {Method::symmetric_eigen, Method::uniformization}) {
    const std::vector<double> q = solve_master_equation(r, q0, tau, m);
    for (std::size_t n = 0; n < 2; ++n) {
      EXPECT_NEAR(q[n * 4 + 0], 0.35, 1e-14);
      EXPECT_NEAR(q[n * 4 + 1], 0.35, 1e-14);
      EXPECT_NEAR(q[n * 4 + 2], 0.15, 1e-14);
      EXPECT_NEAR(q[n * 4 + 3], 0.15, 1e-14);
    }
  }
}

void expect_invalid(const std::function<void()>& call, const std::string& part) {
  try {
    call();
    ADD_FAILURE() << "no exception, expected one mentioning '" << part << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(MasterEquation, BadInputsAreRefusedWithAReason) {
  const MasterEquationRates good = linear_growth_rates(3, 1.0);
  const std::vector<double> q0 = {1, 0, 0}, tau = {0, 1};
  auto solve = [&](MasterEquationRates r, std::vector<double> q, std::vector<double> t) {
    return [=] { solve_master_equation(r, q, t); };
  };
  expect_invalid(solve({0, {}}, {}, tau), "at least 1 band");
  expect_invalid(solve({3, std::vector<double>(8, 1.0)}, q0, tau), "need 9 entries, got 8");
  MasterEquationRates negative = good;
  negative.into[1 * 3 + 2] = -1;
  expect_invalid(solve(negative, q0, tau), "rate from band 2 into band 1");
  MasterEquationRates nan = good;
  nan.into[2] = std::nan("");
  expect_invalid(solve(nan, q0, tau), "not a finite rate");
  MasterEquationRates odd_diagonal = good;  // the diagonal is ignored
  odd_diagonal.into[0] = -5;
  EXPECT_NO_THROW(solve_master_equation(odd_diagonal, q0, tau));
  expect_invalid(solve(good, {1, 0}, tau), "q0 has 2 entries for 3 bands");
  expect_invalid(solve(good, {1, -0.5, 0}, tau), "q0[1]");
  expect_invalid(solve(good, {0, 0, 0}, tau), "not normalisable");
  expect_invalid(solve(good, {1, 0, std::nan("")}, tau), "q0[2]");
  expect_invalid(solve(good, q0, {0, -1e-9}), "tau[1]");
  expect_invalid([] { linear_growth_rates(0, 1.0); }, "at least 1 band");
  expect_invalid([] { linear_growth_rates(4, -1.0); }, "c_hat");
}

}  // namespace
}  // namespace granwave::analysis
