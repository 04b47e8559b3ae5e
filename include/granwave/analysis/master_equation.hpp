#pragma once
// The linear master equation of energy transfer between mode-number bands (thesis eq. 5.2,
// physics.md 11):
//
//   dq_i/dtau = -b^i q_i + sum_{j != i} b^i_j q_j,     tau = t^2,
//
// q_i the fraction of the energy in band i (kappa_i = i + 1 for the 0-based index i).
//
// Index convention: b^i_j = into[i * B + j] is the rate at which band j feeds band i (row =
// receiving band, column = giving band). The outflow of band j is then
//   b^j = sum_{i != j} b^i_j    (the column sum of `into`, diagonal left out),
// which makes sum_i dq_i/dtau = sum_j q_j (sum_{i != j} b^i_j - b^j) = 0 for every q: the
// total energy is conserved exactly, whatever the rates. It is also what the early-time
// fits measure: inserting mode j, band i grows as b^i_j t^2 and mode j decays as 1 - b^j t^2
// with b^j = sum_i b^i_j (mode_rates.hpp; there TransferRates::into[i] of the run inserting
// j is this b^i_j). The thesis writes b^i = sum_j b^i_j with the sum over the other index,
// which coincides when the rates are symmetric, as the linear-growth law b^i_j = c_hat
// kappa_i kappa_j is; for symmetric rates the uniform q_i = 1/B is stationary.
//
// Units: tau in s^2, rates in s^-2 (see mode_rates.hpp).
#include <cstddef>
#include <span>
#include <vector>

namespace granwave::analysis {

struct MasterEquationRates {
  std::size_t bands = 0;     // B
  std::vector<double> into;  // into[i * B + j] = b^i_j: rate from band j into band i (0-based),
                             // diagonal ignored
};

// b^i_j = c_hat (i+1)(j+1) (thesis eq. 5.5), bitwise symmetric. Throws std::invalid_argument
// for bands = 0 or a negative or non-finite c_hat.
MasterEquationRates linear_growth_rates(std::size_t bands, double c_hat);

// The outflow b^j = sum_{i != j} into[i * B + j] of every band (the convention above).
std::vector<double> outflow_rates(const MasterEquationRates& rates);

enum class MasterEquationMethod {
  automatic,        // symmetric_eigen if `into` is exactly symmetric, else uniformization
  symmetric_eigen,  // exact solution from the eigendecomposition (symmetric rates only)
  uniformization,   // any non-negative rates
};

// Solves the master equation from q(0) = q0 / sum(q0) (q0 is normalised to unit total
// energy) and returns q[n * B + band] at each tau[n] (any order, tau >= 0 in s^2).
//
// symmetric_eigen: with symmetric rates the generator is minus a weighted graph Laplacian
// (symmetric, negative semi-definite, the uniform vector in its kernel). It is rotated by a
// Householder reflection that maps the first axis onto the uniform vector, so the
// conserved part q = 1/B is kept exactly and only the (B-1)-dimensional rest is
// diagonalised (LAPACK dsyev); eigenvalues are clamped to <= 0. q(tau) is then exact to
// rounding for any tau, and sum q deviates from 1 by rounding only (~1e-15), however long
// the time.
//
// uniformization: exp(G s) = sum_n Poisson(n; Lambda s) P^n with P = I + G / Lambda,
// Lambda = 1.05 max b^j: P is non-negative and column-stochastic, so every term conserves
// energy and stays non-negative. The series is summed from one tau to the next; once P^n q
// is within 1e-14 (l1) of the stationary distribution the rest of the series is replaced by
// it (P contracts differences in l1, so the error stays below that bound). A step with
// Lambda s > 1024 instead squares the matrix exp(G s / 2^m), Lambda s / 2^m <= 1, m times:
// products of non-negative matrices, no cancellation, cost O(B^3 log(Lambda s)).
//
// q may dip below zero by rounding (~1e-15) where the exact q is zero.
//
// Throws std::invalid_argument for: bands = 0, into.size() != B*B, a negative or
// non-finite off-diagonal rate, q0.size() != B, a negative or non-finite q0 entry or
// sum(q0) = 0 (not normalisable), a negative or non-finite tau, or symmetric_eigen asked
// for non-symmetric rates.
std::vector<double> solve_master_equation(const MasterEquationRates& rates,
                                          std::span<const double> q0, std::span<const double> tau);
std::vector<double> solve_master_equation(const MasterEquationRates& rates,
                                          std::span<const double> q0, std::span<const double> tau,
                                          MasterEquationMethod method);

}  // namespace granwave::analysis
