// The participation ratio of docs/theory.md ("Mode localisation") on vectors with known
// answers, and on the modes of spectra known in closed form: the standing waves of a
// fixed-fixed chain (PR = 2 (N + 1) / 3N for every mode) and the Bloch modes of a periodic
// FCC bar, whose degenerate eigenspaces carry the same weight on every particle.
#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

#include "eigen_test_support.hpp"
#include "granwave/eigen/frozen_network.hpp"
#include "granwave/eigen/mode_analysis.hpp"
#include "granwave/eigen/spectrum.hpp"

namespace granwave {
namespace {

using namespace eigen_test;

TEST(ParticipationRatio, OneParticleUniformTranslationAndRotationsIgnored) {
  const int n = 10;
  const std::vector<double> mass(n, 2.0);
  std::vector<double> one(3 * n, 0.0), uniform(3 * n, 0.0);
  one[3 * 4 + 1] = 0.7;
  for (int i = 0; i < n; ++i) uniform[3 * i + 2] = 0.3;
  EXPECT_NEAR(participation_ratio(one, mass, 3), 1.0 / n, 1e-15);
  EXPECT_NEAR(participation_ratio(uniform, mass, 3), 1.0, 1e-15);
  EXPECT_EQ(participation_ratio(std::vector<double>(3 * n, 0.0), mass, 3), 0.0);
  // Six DOFs per particle: the rotations (last three) do not count.
  std::vector<double> spins(6 * n, 0.0);
  for (int i = 0; i < n; ++i) spins[6 * i + 3 + i % 3] = 1.0 + i;
  spins[6 * 2] = 1.0;
  EXPECT_NEAR(participation_ratio(spins, mass, 6), 1.0 / n, 1e-15);
}

TEST(ParticipationRatio, MassWeightedHalfTheParticles) {
  // Equal displacement of half the particles: PR = 1/2 whatever the common mass; a
  // heavier half dominates the weights.
  const int n = 8;
  std::vector<double> u(3 * n, 0.0), equal(n, 3.0), heavy(n, 1.0);
  for (int i = 0; i < n / 2; ++i) u[3 * i] = 1.0;
  EXPECT_NEAR(participation_ratio(u, equal, 3), 0.5, 1e-15);
  for (int i = 0; i < n; ++i) u[3 * i] = 1.0;
  for (int i = 0; i < n / 2; ++i) heavy[i] = 3.0;
  // w = 3 on half, 1 on the other half: (4 n / 2)^2 / (n (9 + 1) n / 2) = 0.8
  EXPECT_NEAR(participation_ratio(u, heavy, 3), 0.8, 1e-15);
}

struct Modes {
  std::vector<double> eigenvalue, pr, density_of_cluster;
  std::vector<std::vector<double>> weights;  // m_i |u_i|^2 per mode
};

Modes solve(const Packing& packing, const SpringModel& model) {
  const FrozenNetwork net = freeze_network(packing, model);
  const DistributedSystem system(net, {0, net.n_blocks()}, PETSC_COMM_SELF);
  const double bound = system.eigenvalue_bound() * 1.001;
  Modes m;
  eigenpairs_in_interval(
      system, -1e-3 * bound, bound, true, [&](double v, std::span<const double> x) {
        m.eigenvalue.push_back(v);
        m.pr.push_back(participation_ratio(x, net.block_mass, 3));
        std::vector<double> w;
        for (std::int64_t b = 0; b < net.n_blocks(); ++b)
          w.push_back(net.block_mass[b] * (x[3 * b] * x[3 * b] + x[3 * b + 1] * x[3 * b + 1] +
                                           x[3 * b + 2] * x[3 * b + 2]));
        m.weights.push_back(w);
      });
  return m;
}

TEST(ParticipationRatio, FixedChainStandingWaves) {
  // u_i = sin(j pi i / (N + 1)), i = 1..N free: sum sin^2 = (N + 1)/2, sum sin^4 = 3 (N + 1)/8
  // (N + 1 = 15 odd, so no j has 2j a multiple of it).
  const int n = 16, free = n - 2;
  const Modes m = solve(fixed_chain(n), {kKn, 0.3 * kKn, false});
  ASSERT_EQ(m.pr.size(), 3u * free);
  for (std::size_t e = 0; e < m.pr.size(); ++e)
    EXPECT_NEAR(m.pr[e], 2.0 * (free + 1) / (3.0 * free), 1e-9) << "mode " << e;
}

TEST(ParticipationRatio, PeriodicBarBlochModesAreExtended) {
  // Every eigenspace of the periodic bar commutes with the lattice translations, so its
  // M-orthonormal basis puts the same total weight on every particle (d / N for a
  // d-fold eigenvalue), whatever basis SLEPc returned. Then each mode has w_i <= d / N and
  // PR >= 1/d: no mode is localised.
  const Modes m = solve(periodic_fcc(4, 4, 6), {kKn, 0.0, false});
  const std::size_t n = m.weights.front().size();
  const double scale = m.eigenvalue.back();
  std::size_t first = 0, clusters = 0;
  while (first < m.eigenvalue.size()) {
    std::size_t end = first + 1;
    while (end < m.eigenvalue.size() && m.eigenvalue[end] - m.eigenvalue[end - 1] < 1e-7 * scale)
      ++end;
    const double d = static_cast<double>(end - first);
    for (std::size_t i = 0; i < n; ++i) {
      double sum = 0.0;
      for (std::size_t e = first; e < end; ++e) sum += m.weights[e][i];
      ASSERT_NEAR(sum, d / n, 1e-7 * d / n) << "cluster at " << m.eigenvalue[first];
    }
    for (std::size_t e = first; e < end; ++e) {
      EXPECT_GE(m.pr[e], 1.0 / d - 1e-9);
      EXPECT_LE(m.pr[e], 1.0 + 1e-12);
    }
    ++clusters;
    first = end;
  }
  EXPECT_GT(clusters, 20u);  // the bar's spectrum is not one cluster
}

}  // namespace
}  // namespace granwave
