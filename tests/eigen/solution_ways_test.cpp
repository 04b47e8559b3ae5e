// The three ways to the spectrum agree where they overlap: an interval by spectrum slicing
// holds exactly the all-modes eigenvalues inside it, inertia counts are the exact
// cumulative counts, and the kernel polynomial estimate follows them.
#include <gtest/gtest.h>

#include <algorithm>

#include "eigen_test_support.hpp"
#include "granwave/eigen/frozen_network.hpp"
#include "granwave/eigen/mode_analysis.hpp"
#include "granwave/eigen/spectrum.hpp"

namespace granwave {
namespace {

using namespace eigen_test;

struct Problem {
  Packing packing = periodic_fcc(4, 4, 6);
  FrozenNetwork net = freeze_network(packing, {kKn, 0.0, false});
  DistributedSystem system{net, {0, net.n_blocks()}, PETSC_COMM_SELF};
  double bound = system.eigenvalue_bound() * 1.001;
  std::vector<double> all = eigenpairs_in_interval(system, -1e-3 * bound, bound, false, {});

  std::int64_t exact_below(double lambda) const {
    return std::count_if(all.begin(), all.end(), [&](double v) { return v < lambda; });
  }
};

TEST(EigenSolutionWays, IntervalHoldsTheAllModesEigenvaluesInside) {
  const Problem p;
  ASSERT_EQ(static_cast<PetscInt>(p.all.size()), p.system.n_dofs());
  // Edges in gaps of the spectrum (the lattice's clusters are degenerate), so that
  // membership does not depend on rounding.
  auto gap_after = [&](std::size_t i) {
    while (p.all[i + 1] - p.all[i] < 1e-3 * p.all.back()) ++i;
    return i;
  };
  const std::size_t first = gap_after(100), last = gap_after(250);
  const double lo = 0.5 * (p.all[first] + p.all[first + 1]);
  const double hi = 0.5 * (p.all[last] + p.all[last + 1]);
  const std::vector<double> inside = eigenpairs_in_interval(p.system, lo, hi, false, {});
  const std::vector<double> expected(p.all.begin() + first + 1, p.all.begin() + last + 1);
  expect_same_spectrum(inside, expected, 1e-10, 0.0);
}

TEST(EigenSolutionWays, InertiaCountsAreTheExactCounts) {
  const Problem p;
  for (double fraction : {0.05, 0.3, 0.55, 0.8}) {
    const double sigma = fraction * p.all.back();
    EXPECT_EQ(count_eigenvalues_below(p.system, sigma), p.exact_below(sigma)) << fraction;
  }
}

TEST(EigenSolutionWays, KernelPolynomialCountsFollowTheExactCounts) {
  const Problem p;
  const ChebyshevMoments m = kpm_moments(p.system, 200, 32, 7);
  EXPECT_NEAR(m.mu[0], 1.0, 1e-12);  // tr T_0 / n exactly: sign vectors have |v|^2 = n
  EXPECT_DOUBLE_EQ(kpm_count_below(m, -p.bound), 0.0);
  EXPECT_DOUBLE_EQ(kpm_count_below(m, 2.0 * p.bound), static_cast<double>(p.all.size()));
  // Between the clusters of this small lattice the smoothed count is within a few
  // percent of the total; a wrong moment or kernel misses by far more.
  const double n = static_cast<double>(p.all.size());
  for (double fraction : {0.2, 0.45, 0.7, 0.9}) {
    const double sigma = fraction * p.all.back();
    EXPECT_NEAR(kpm_count_below(m, sigma), static_cast<double>(p.exact_below(sigma)), 0.04 * n)
        << fraction;
  }
}

}  // namespace
}  // namespace granwave
