// The master equation for any non-negative rates by uniformization (master_equation.hpp):
// exp(G s) v = sum_k Poisson(k; Lambda s) P^k v, P = I + G / Lambda. With Lambda above every
// outflow, P is non-negative with unit column sums, so each term keeps the energy and the
// sign of v, and the truncated series has no stability limit however stiff G is. Long steps
// square exp(G s / 2^m) instead, a product of non-negative matrices.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "master_equation_detail.hpp"

extern "C" void dgesv_(const int* n, const int* nrhs, double* a, const int* lda, int* ipiv,
                       double* b, const int* ldb, int* info);

namespace granwave::analysis::detail {

namespace {

// Distance (l1) below which P^k v counts as relaxed: the rest of the series is then the
// stationary distribution to this accuracy, since ||P d||_1 <= ||d||_1.
constexpr double kRelaxed = 1e-14;
// The series stops past the Poisson mode once the remaining tail weight is below this.
constexpr double kTail = 1e-17;
// Steps with more expected jumps than this are taken by squaring the matrix exponential
// of a short step, so that the cost does not grow with Lambda tau.
constexpr double kLongestVectorSeries = 1024;

double l1_distance(std::span<const double> a, std::span<const double> b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += std::abs(a[i] - b[i]);
  return d;
}

// The stationary distribution (G pi = 0, sum pi = 1) if unique and well resolved, else empty.
std::vector<double> stationary(std::span<const double> g, std::size_t bands, double lambda) {
  const int n = static_cast<int>(bands), one = 1;
  std::vector<double> a(bands * bands);
  for (std::size_t r = 0; r < bands; ++r)
    for (std::size_t c = 0; c < bands; ++c) a[c * bands + r] = g[r * bands + c] / lambda;
  // The last equation is redundant (columns of G sum to zero): replace it by sum pi = 1.
  for (std::size_t c = 0; c < bands; ++c) a[c * bands + bands - 1] = 1.0;
  std::vector<double> pi(bands, 0.0);
  pi[bands - 1] = 1.0;
  std::vector<int> pivots(bands);
  int info = 0;
  dgesv_(&n, &one, a.data(), &n, pivots.data(), pi.data(), &n, &info);
  if (info != 0) return {};  // several closed groups of bands: no unique limit
  double residual = 0;
  for (std::size_t r = 0; r < bands; ++r) {
    if (!std::isfinite(pi[r]) || pi[r] < -kRelaxed) return {};
    double row = 0;
    for (std::size_t c = 0; c < bands; ++c) row += g[r * bands + c] * pi[c];
    residual += std::abs(row) / lambda;
  }
  if (residual > kRelaxed) return {};
  const double total = std::accumulate(pi.begin(), pi.end(), 0.0);
  for (double& p : pi) p /= total;
  return pi;
}

class Uniformization {
 public:
  Uniformization(std::span<const double> g, std::size_t bands) : bands_(bands) {
    double largest = 0;
    for (std::size_t j = 0; j < bands; ++j) largest = std::max(largest, -g[j * bands + j]);
    // Strictly above the largest outflow so that P has a positive diagonal: aperiodic, and
    // P^k v converges to the stationary distribution.
    lambda_ = 1.05 * largest;
    if (lambda_ == 0) return;
    p_.assign(g.begin(), g.end());
    for (double& v : p_) v /= lambda_;
    for (std::size_t j = 0; j < bands; ++j) p_[j * bands + j] += 1.0;
    pi_ = stationary(g, bands, lambda_);
  }

  // v <- exp(G s) v.
  void advance(std::vector<double>& v, double s) {
    if (lambda_ == 0 || s == 0) return;
    const double x = lambda_ * s;
    if (!std::isfinite(x))
      throw std::invalid_argument(
          "master equation: rate times tau overflows (Lambda tau = " + std::to_string(x) + ")");
    if (x <= kLongestVectorSeries || relaxed(v)) {
      vector_series(v, x);
    } else {
      std::vector<double> e = exponential_by_squaring(x), out(bands_);
      multiply(e, v, out);
      v.swap(out);
    }
  }

 private:
  bool relaxed(const std::vector<double>& v) const {
    return !pi_.empty() && l1_distance(v, pi_) <= kRelaxed;
  }

  // sum_k Poisson(k; x) P^k v, ending early once P^k v is relaxed.
  void vector_series(std::vector<double>& v, double x) const {
    const double log_x = std::log(x);
    std::vector<double> term = v, next(bands_), sum(bands_, 0.0);
    double weight_sum = 0;
    for (std::size_t k = 0;; ++k) {
      const double kd = static_cast<double>(k);
      const double weight = std::exp(-x + kd * log_x - std::lgamma(kd + 1));
      for (std::size_t i = 0; i < bands_; ++i) sum[i] += weight * term[i];
      weight_sum += weight;
      if (relaxed(term)) {
        for (std::size_t i = 0; i < bands_; ++i) sum[i] += (1.0 - weight_sum) * pi_[i];
        break;
      }
      if (past_the_tail(kd, x, weight)) {
        for (double& value : sum) value /= weight_sum;
        break;
      }
      multiply(p_, term, next);
      term.swap(next);
    }
    v.swap(sum);
  }

  // exp(G s) as a matrix, x = Lambda s: the series for x / 2^m <= 1, squared m times.
  // Every factor is non-negative, so the products have no cancellation.
  std::vector<double> exponential_by_squaring(double x) const {
    const int m = std::max(0, static_cast<int>(std::ceil(std::log2(x))));
    const double x0 = std::ldexp(x, -m), log_x0 = std::log(x0);
    const std::size_t b = bands_;
    std::vector<double> term(b * b, 0.0), next(b * b), e(b * b, 0.0);
    for (std::size_t i = 0; i < b; ++i) term[i * b + i] = 1.0;
    for (std::size_t k = 0;; ++k) {
      const double kd = static_cast<double>(k);
      const double weight = std::exp(-x0 + kd * log_x0 - std::lgamma(kd + 1));
      for (std::size_t i = 0; i < b * b; ++i) e[i] += weight * term[i];
      if (past_the_tail(kd, x0, weight)) break;
      matrix_product(p_, term, next);
      term.swap(next);
    }
    unit_column_sums(e);
    for (int squaring = 0; squaring < m; ++squaring) {
      matrix_product(e, e, next);
      e.swap(next);
      unit_column_sums(e);
    }
    return e;
  }

  // Squaring doubles a relative error in the column sums each time, so after m squarings
  // energy would leak as 2^m rounding errors; the exact exponential has unit column sums
  // (energy is conserved), so they are restored after each product.
  void unit_column_sums(std::vector<double>& e) const {
    const std::size_t b = bands_;
    for (std::size_t j = 0; j < b; ++j) {
      double sum = 0;
      for (std::size_t i = 0; i < b; ++i) sum += e[i * b + j];
      for (std::size_t i = 0; i < b; ++i) e[i * b + j] /= sum;
    }
  }

  // Past the mode the Poisson weights fall faster than geometrically (ratio x / (k + 1)),
  // so the tail after term k is below weight / (1 - x / (k + 1)).
  static bool past_the_tail(double k, double x, double weight) {
    return k + 1 > x && weight / (1.0 - x / (k + 1)) < kTail;
  }

  void multiply(const std::vector<double>& a, const std::vector<double>& in,
                std::vector<double>& out) const {
    for (std::size_t i = 0; i < bands_; ++i) {
      double s = 0;
      const double* row = a.data() + i * bands_;
      for (std::size_t j = 0; j < bands_; ++j) s += row[j] * in[j];
      out[i] = s;
    }
  }

  void matrix_product(const std::vector<double>& a, const std::vector<double>& b,
                      std::vector<double>& out) const {
    const std::size_t n = bands_;
    std::fill(out.begin(), out.end(), 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < n; ++k) {
        const double aik = a[i * n + k];
        if (aik == 0.0) continue;
        for (std::size_t j = 0; j < n; ++j) out[i * n + j] += aik * b[k * n + j];
      }
  }

  std::size_t bands_;
  double lambda_ = 0;
  std::vector<double> p_;
  std::vector<double> pi_;  // empty: no unique stationary distribution
};

}  // namespace

std::vector<double> solve_by_uniformization(std::span<const double> generator, std::size_t bands,
                                            std::span<const double> q0,
                                            std::span<const double> tau) {
  Uniformization u(generator, bands);
  std::vector<std::size_t> order(tau.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return tau[a] < tau[b]; });
  std::vector<double> q(tau.size() * bands), v(q0.begin(), q0.end());
  double at = 0;
  for (std::size_t n : order) {
    u.advance(v, tau[n] - at);
    at = tau[n];
    std::copy(v.begin(), v.end(), q.begin() + static_cast<std::ptrdiff_t>(n * bands));
  }
  return q;
}

}  // namespace granwave::analysis::detail
