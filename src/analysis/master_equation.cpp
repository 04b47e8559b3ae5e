// Rates, checks and the choice of method for granwave/analysis/master_equation.hpp.
#include "granwave/analysis/master_equation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "master_equation_detail.hpp"

namespace granwave::analysis {

namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument("master equation: " + message);
}

void check_rates(const MasterEquationRates& rates) {
  const std::size_t b = rates.bands;
  require(b >= 1, "needs at least 1 band");
  require(rates.into.size() == b * b, "rates for " + std::to_string(b) + " bands need " +
                                          std::to_string(b * b) + " entries, got " +
                                          std::to_string(rates.into.size()));
  for (std::size_t i = 0; i < b; ++i)
    for (std::size_t j = 0; j < b; ++j) {
      if (i == j) continue;
      const double r = rates.into[i * b + j];
      if (!(std::isfinite(r) && r >= 0))  // B^2 checks: the message only when needed
        require(false, "rate from band " + std::to_string(j) + " into band " + std::to_string(i) +
                           " (0-based) is " + std::to_string(r) + ", not a finite rate >= 0");
    }
}

std::vector<double> normalised_start(std::span<const double> q0, std::size_t bands) {
  require(q0.size() == bands, "q0 has " + std::to_string(q0.size()) + " entries for " +
                                  std::to_string(bands) + " bands");
  double total = 0;
  for (std::size_t i = 0; i < q0.size(); ++i) {
    if (!(std::isfinite(q0[i]) && q0[i] >= 0))
      require(false, "q0[" + std::to_string(i) + "] = " + std::to_string(q0[i]) +
                         " is not a finite energy >= 0");
    total += q0[i];
  }
  require(total > 0 && std::isfinite(total),
          "q0 is not normalisable (its sum is " + std::to_string(total) + ")");
  std::vector<double> q(q0.begin(), q0.end());
  for (double& v : q) v /= total;
  return q;
}

bool exactly_symmetric(const MasterEquationRates& rates) {
  const std::size_t b = rates.bands;
  for (std::size_t i = 0; i < b; ++i)
    for (std::size_t j = i + 1; j < b; ++j)
      if (rates.into[i * b + j] != rates.into[j * b + i]) return false;
  return true;
}

}  // namespace

MasterEquationRates linear_growth_rates(std::size_t bands, double c_hat) {
  require(bands >= 1, "needs at least 1 band");
  require(std::isfinite(c_hat) && c_hat >= 0,
          "c_hat = " + std::to_string(c_hat) + " is not a finite rate >= 0");
  MasterEquationRates rates;
  rates.bands = bands;
  rates.into.assign(bands * bands, 0.0);
  for (std::size_t i = 0; i < bands; ++i)
    for (std::size_t j = 0; j < bands; ++j)
      if (i != j)  // the integer product first, so that b^i_j and b^j_i are the same bits
        rates.into[i * bands + j] = c_hat * static_cast<double>((i + 1) * (j + 1));
  return rates;
}

std::vector<double> outflow_rates(const MasterEquationRates& rates) {
  check_rates(rates);
  const std::size_t b = rates.bands;
  std::vector<double> out(b, 0.0);
  for (std::size_t j = 0; j < b; ++j)
    for (std::size_t i = 0; i < b; ++i)
      if (i != j) out[j] += rates.into[i * b + j];
  return out;
}

std::vector<double> solve_master_equation(const MasterEquationRates& rates,
                                          std::span<const double> q0, std::span<const double> tau) {
  return solve_master_equation(rates, q0, tau, MasterEquationMethod::automatic);
}

std::vector<double> solve_master_equation(const MasterEquationRates& rates,
                                          std::span<const double> q0, std::span<const double> tau,
                                          MasterEquationMethod method) {
  check_rates(rates);
  const std::vector<double> start = normalised_start(q0, rates.bands);
  for (std::size_t n = 0; n < tau.size(); ++n)
    if (!(std::isfinite(tau[n]) && tau[n] >= 0))
      require(false, "tau[" + std::to_string(n) + "] = " + std::to_string(tau[n]) +
                         " is not a finite tau = t^2 >= 0");
  const bool symmetric = exactly_symmetric(rates);
  if (method == MasterEquationMethod::automatic)
    method =
        symmetric ? MasterEquationMethod::symmetric_eigen : MasterEquationMethod::uniformization;
  require(method != MasterEquationMethod::symmetric_eigen || symmetric,
          "the symmetric eigen method needs symmetric rates (into[i*B+j] == into[j*B+i])");
  const std::vector<double> g = detail::generator(rates.into, rates.bands);
  if (method == MasterEquationMethod::symmetric_eigen)
    return detail::solve_by_symmetric_eigen(g, rates.bands, start, tau);
  return detail::solve_by_uniformization(g, rates.bands, start, tau);
}

namespace detail {

std::vector<double> generator(std::span<const double> into, std::size_t bands) {
  std::vector<double> g(into.begin(), into.end());
  for (std::size_t j = 0; j < bands; ++j) {
    double outflow = 0;
    for (std::size_t i = 0; i < bands; ++i)
      if (i != j) outflow += g[i * bands + j];
    g[j * bands + j] = -outflow;
  }
  return g;
}

}  // namespace detail

}  // namespace granwave::analysis
