// The blocked storage on the ranks of MPI_COMM_WORLD (MPISBAIJ, upper-triangle blocks of
// each z-slab) against the scalar storage in one process (MPIAIJ, the whole matrix): the
// same Gershgorin bound, the same Chebyshev moments to round-off and the same exact
// counts. Run by ctest at 1-4 ranks, with slabs of unequal size at 3.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

#include "eigen_test_support.hpp"
#include "granwave/eigen/frozen_network.hpp"
#include "granwave/eigen/spectrum.hpp"

namespace granwave {
namespace {

using namespace eigen_test;

void expect_blocked_matches_scalar(const SpringModel& model) {
  const Packing packing = periodic_fcc(4, 4, 8);
  const FrozenNetwork net = freeze_network(packing, model);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const DistributedSystem scalar(net, {0, net.n_blocks()}, MPI_COMM_SELF, MatrixStorage::scalar);
  const DistributedSystem blocked(net, slab_block_range(net, packing, rank, ranks), MPI_COMM_WORLD,
                                  MatrixStorage::blocked);
  // The bound is a maximum of row sums computed alike on every rank: exact.
  EXPECT_EQ(blocked.eigenvalue_bound(), scalar.eigenvalue_bound());

  const int moments = 120, vectors = 3;
  const ChebyshevMoments a = kpm_moments(scalar, moments, vectors, 5);
  const ChebyshevMoments b = kpm_moments(blocked, moments, vectors, 5);
  ASSERT_EQ(b.mu.size(), a.mu.size());
  EXPECT_EQ(b.centre, a.centre);
  EXPECT_EQ(b.half_width, a.half_width);
  // |mu_n| <= 1; the sums of the products run in another order, nothing more.
  for (std::size_t n = 0; n < a.mu.size(); ++n) EXPECT_NEAR(b.mu[n], a.mu[n], 1e-12) << n;
  // A lost lower triangle or a slab coupling would move the moments by O(1).
  double spread = 0.0;
  for (std::size_t n = 1; n < a.mu.size(); ++n) spread = std::max(spread, std::abs(a.mu[n]));
  EXPECT_GT(spread, 0.05);

  for (double fraction : {0.1, 0.37, 0.64, 0.9}) {
    const double sigma = fraction * scalar.eigenvalue_bound();
    EXPECT_EQ(count_eigenvalues_below(blocked, sigma), count_eigenvalues_below(scalar, sigma))
        << fraction;
  }
}

TEST(KpmStorageRanks, BlockedTranslationsGiveTheScalarMoments) {
  expect_blocked_matches_scalar({kKn, 0.0, false});
}

TEST(KpmStorageRanks, BlockedRotationsGiveTheScalarMoments) {
  expect_blocked_matches_scalar({kKn, 0.4 * kKn, true});
}

}  // namespace
}  // namespace granwave
