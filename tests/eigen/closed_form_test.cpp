// All modes from the distributed assembly and SLEPc against spectra known in closed form:
// the fixed-fixed chain and the Bloch frequencies at the allowed wave vectors of a small
// periodic FCC bar (thesis 3.3, 5.2.5), to 1e-8 relative.
#include <gtest/gtest.h>

#include "eigen_test_support.hpp"
#include "granwave/eigen/frozen_network.hpp"
#include "granwave/eigen/spectrum.hpp"

namespace granwave {
namespace {

using namespace eigen_test;

std::vector<double> all_modes(const Packing& packing, const SpringModel& model) {
  const FrozenNetwork net = freeze_network(packing, model);
  const DistributedSystem system(net, {0, net.n_blocks()}, PETSC_COMM_SELF);
  const double bound = system.eigenvalue_bound() * 1.001;
  return eigenpairs_in_interval(system, -1e-3 * bound, bound, false, {});
}

TEST(EigenClosedForm, FixedChainLongitudinalAndTransverse) {
  const int n = 16;
  const double kt = 0.3 * kKn;
  const std::vector<double> lambda = all_modes(fixed_chain(n), {kKn, kt, false});
  expect_same_spectrum(lambda, chain_eigenvalues(n, kKn, kt), 1e-8, 0.0);
}

TEST(EigenClosedForm, PeriodicFccBarBlochFrequencies) {
  const std::vector<double> exact = fcc_bloch_eigenvalues(4, 4, 6);
  const std::vector<double> lambda = all_modes(periodic_fcc(4, 4, 6), {kKn, 0.0, false});
  // Zero modes (k = 0) are compared on the scale of the largest eigenvalue.
  expect_same_spectrum(lambda, exact, 1e-8, 1e-4 * exact.back());
}

TEST(EigenClosedForm, DenseBaselineAgreesWithTheClosedForm) {
  const FrozenNetwork net = freeze_network(periodic_fcc(4, 4, 4), {kKn, 0.0, false});
  const std::vector<double> exact = fcc_bloch_eigenvalues(4, 4, 4);
  expect_same_spectrum(dense_eigenvalues(dense_stiffness(net), mass_diagonal(net)), exact, 1e-8,
                       1e-4 * exact.back());
}

}  // namespace
}  // namespace granwave
