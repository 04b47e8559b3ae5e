// Exact solution of the master equation with symmetric rates (master_equation.hpp).
//
// G is symmetric with G 1 = 0. The Householder reflection H = I - beta w w^T, w = e_0 - u,
// u = 1/sqrt(B), swaps e_0 and u, so H G H has a zero first row and column: the uniform
// part of q is conserved as is, and only the trailing (B-1) x (B-1) block A is
// diagonalised. Then q(tau) = 1/B + H [0; V exp(Lambda tau) V^T y0] with y0 the trailing
// part of H q0, and the correction sums to zero by construction.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "master_equation_detail.hpp"

extern "C" void dsyev_(const char* jobz, const char* uplo, const int* n, double* a, const int* lda,
                       double* w, double* work, const int* lwork, int* info);

namespace granwave::analysis::detail {

namespace {

struct Reflection {
  std::vector<double> w;
  double beta = 0;

  // x -> H x in place.
  void apply(std::span<double> x) const {
    double wx = 0;
    for (std::size_t i = 0; i < x.size(); ++i) wx += w[i] * x[i];
    for (std::size_t i = 0; i < x.size(); ++i) x[i] -= beta * wx * w[i];
  }
};

Reflection uniform_reflection(std::size_t bands) {
  Reflection h;
  const double u = 1.0 / std::sqrt(static_cast<double>(bands));
  h.w.assign(bands, -u);
  h.w[0] += 1.0;
  double ww = 0;
  for (double v : h.w) ww += v * v;
  h.beta = 2.0 / ww;
  return h;
}

// Eigenvalues (ascending) and eigenvectors (column k at [k * n, (k + 1) * n)) of the
// symmetric n x n matrix a.
void symmetric_eigen(std::vector<double>& a, int n, std::vector<double>& values) {
  values.assign(static_cast<std::size_t>(n), 0.0);
  const char jobz = 'V', uplo = 'U';
  int info = 0, lwork = -1;
  double query = 0;
  dsyev_(&jobz, &uplo, &n, a.data(), &n, values.data(), &query, &lwork, &info);
  lwork = std::max(1, static_cast<int>(query));
  std::vector<double> work(static_cast<std::size_t>(lwork));
  dsyev_(&jobz, &uplo, &n, a.data(), &n, values.data(), work.data(), &lwork, &info);
  if (info != 0)
    throw std::runtime_error("master equation: dsyev failed with info = " + std::to_string(info));
}

}  // namespace

std::vector<double> solve_by_symmetric_eigen(std::span<const double> generator, std::size_t bands,
                                             std::span<const double> q0,
                                             std::span<const double> tau) {
  const std::size_t b = bands, m = bands - 1;
  std::vector<double> q(tau.size() * b, 1.0);
  if (b == 1) return q;

  // A = H G H, column by column: G H e_c = G (e_c - beta w_c w) for each c, then H on the left.
  const Reflection h = uniform_reflection(b);
  std::vector<double> gw(b, 0.0);
  for (std::size_t i = 0; i < b; ++i)
    for (std::size_t j = 0; j < b; ++j) gw[i] += generator[i * b + j] * h.w[j];
  std::vector<double> full(b * b), column(b);
  for (std::size_t c = 0; c < b; ++c) {
    for (std::size_t i = 0; i < b; ++i) column[i] = generator[i * b + c] - h.beta * gw[i] * h.w[c];
    h.apply(column);
    std::copy(column.begin(), column.end(), full.begin() + static_cast<std::ptrdiff_t>(c * b));
  }
  // The trailing block, symmetrised against rounding (column-major, as LAPACK wants).
  std::vector<double> a(m * m);
  for (std::size_t c = 0; c < m; ++c)
    for (std::size_t r = 0; r < m; ++r)
      a[c * m + r] = 0.5 * (full[(c + 1) * b + (r + 1)] + full[(r + 1) * b + (c + 1)]);
  std::vector<double> lambda;
  symmetric_eigen(a, static_cast<int>(m), lambda);
  // A Laplacian is negative semi-definite; a positive value is rounding around a zero mode
  // (rates that split the bands into groups that do not exchange energy).
  for (double& l : lambda) l = std::min(l, 0.0);

  std::vector<double> y0(q0.begin(), q0.end());
  h.apply(y0);
  std::vector<double> coefficient(m, 0.0);
  for (std::size_t k = 0; k < m; ++k)
    for (std::size_t r = 0; r < m; ++r) coefficient[k] += a[k * m + r] * y0[r + 1];

  const double uniform = 1.0 / static_cast<double>(b);
  std::vector<double> z(b), decayed(m);
  for (std::size_t n = 0; n < tau.size(); ++n) {
    if (tau[n] == 0) {  // exp(0) = I: the start itself, not its round trip through V
      std::copy(q0.begin(), q0.end(), q.begin() + static_cast<std::ptrdiff_t>(n * b));
      continue;
    }
    for (std::size_t k = 0; k < m; ++k) decayed[k] = std::exp(lambda[k] * tau[n]) * coefficient[k];
    std::fill(z.begin(), z.end(), 0.0);
    for (std::size_t k = 0; k < m; ++k) {
      if (decayed[k] == 0.0) continue;
      for (std::size_t r = 0; r < m; ++r) z[r + 1] += a[k * m + r] * decayed[k];
    }
    h.apply(z);
    for (std::size_t i = 0; i < b; ++i) q[n * b + i] = uniform + z[i];
  }
  return q;
}

}  // namespace granwave::analysis::detail
