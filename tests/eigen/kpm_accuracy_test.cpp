// The accuracy the kernel polynomial estimate states (eigen.kpm_count_error) holds: the
// estimate from kpm_vectors_for(...) random vectors differs from the same Jackson series
// built on the exact spectrum by less than three stated standard errors, and the vector
// count follows from the accuracy as 1/sqrt(vectors x DOFs); the exact count checks shrink
// with the size of their factorisations.
#include <gtest/gtest.h>

#include <cmath>

#include "eigen_test_support.hpp"
#include "granwave/eigen/eigen_analysis.hpp"
#include "granwave/eigen/frozen_network.hpp"
#include "granwave/eigen/spectrum.hpp"

namespace granwave {
namespace {

using namespace eigen_test;

TEST(KpmAccuracy, VectorCountFollowsTheStatedError) {
  // The large-bar input's accuracy: 8 vectors at 201,600 DOFs, 2 at 1M, 1 at 10M.
  EXPECT_EQ(kpm_vectors_for(201600, 1.12e-3), 8);
  EXPECT_EQ(kpm_vectors_for(1008000, 1.12e-3), 2);
  EXPECT_EQ(kpm_vectors_for(10080000, 1.12e-3), 1);
  for (std::int64_t n : {288, 9600, 201600, 1008000})
    for (double error : {1e-3, 1e-2, 5e-2}) {
      const int vectors = kpm_vectors_for(n, error);
      EXPECT_LE(kpm_count_error_of(n, vectors), error) << n << " " << error;
      if (vectors > 1) {
        EXPECT_GT(kpm_count_error_of(n, vectors - 1), error) << n << " " << error;
      }
    }
  EXPECT_NEAR(kpm_count_error_of(201600, 8), std::sqrt(2.0 / (8.0 * 201600.0)), 1e-18);
}

TEST(KpmAccuracy, CountChecksShrinkWithTheFactorisedSize) {
  EXPECT_EQ(affordable_count_checks(3, 192), 3);
  EXPECT_EQ(affordable_count_checks(5, 201600), 5);
  EXPECT_EQ(affordable_count_checks(5, 1008000), 1);
  EXPECT_EQ(affordable_count_checks(5, 10080000), 0);
  EXPECT_EQ(affordable_count_checks(0, 1000), 0);
}

// mu_n = sum_k T_n(x_k) / n over the exact eigenvalues: the series without sampling error.
ChebyshevMoments exact_moments(const std::vector<double>& eigenvalues,
                               const ChebyshevMoments& like) {
  ChebyshevMoments m = like;
  for (double& mu : m.mu) mu = 0.0;
  for (double v : eigenvalues) {
    const double theta = std::acos((v - m.centre) / m.half_width);
    for (std::size_t n = 0; n < m.mu.size(); ++n) m.mu[n] += std::cos(n * theta);
  }
  for (double& mu : m.mu) mu /= static_cast<double>(eigenvalues.size());
  return m;
}

TEST(KpmAccuracy, SamplingErrorStaysWithinTheStatedError) {
  const Packing packing = periodic_fcc(4, 4, 6);
  const FrozenNetwork net = freeze_network(packing, {kKn, 0.0, false});
  const DistributedSystem system(net, {0, net.n_blocks()}, PETSC_COMM_SELF, MatrixStorage::blocked);
  const DistributedSystem for_slicing(net, {0, net.n_blocks()}, PETSC_COMM_SELF);
  const double bound = system.eigenvalue_bound() * 1.001;
  const std::vector<double> all =
      eigenpairs_in_interval(for_slicing, -1e-3 * bound, bound, false, {});
  ASSERT_EQ(static_cast<std::int64_t>(all.size()), net.n_dofs());
  const double n = static_cast<double>(net.n_dofs());
  for (double stated : {0.02, 0.05}) {
    const int vectors = kpm_vectors_for(net.n_dofs(), stated);
    for (std::uint64_t seed : {1, 2, 3}) {
      const ChebyshevMoments sampled = kpm_moments(system, 150, vectors, seed);
      const ChebyshevMoments exact = exact_moments(all, sampled);
      double largest = 0.0;
      for (double fraction : {0.15, 0.3, 0.45, 0.6, 0.75, 0.9}) {
        const double lambda = fraction * all.back();
        const double error = kpm_count_below(sampled, lambda) - kpm_count_below(exact, lambda);
        largest = std::max(largest, std::abs(error) / n);
        EXPECT_LT(std::abs(error) / n, 3.0 * kpm_count_error_of(net.n_dofs(), vectors))
            << stated << " seed " << seed << " at " << fraction;
      }
      // The sampling error is there (the check is not vacuous) and of the stated order.
      EXPECT_GT(largest, 0.02 * stated) << stated << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace granwave
