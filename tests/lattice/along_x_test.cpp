// The crystal turned along its x axis (packing.orientation = "x", along_crystal_x): the
// branches along the bar's z are those of the reference lattice along x, its zone ends at
// the K point, and its long-wave slopes are the stiffness tensor's V_px and V_sx.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "granwave/analysis/stiffness_tensor.hpp"
#include "lattice_fixture.hpp"

namespace granwave {
namespace {

const Vec3 kX{1, 0, 0}, kZ{0, 0, 1};

std::array<double, kBranches> sorted_at(const Dispersion& d, std::size_t i) {
  std::array<double, kBranches> f{};
  for (int b = 0; b < kBranches; ++b) f[b] = d.omega_at(i, b);
  std::sort(f.begin(), f.end());
  return f;
}

class AlongX : public ::testing::TestWithParam<double> {};

TEST_P(AlongX, BarAxisOfTheTurnedLatticeIsTheCrystalX) {
  const BravaisLattice reference = test::reference_lattice();
  const BravaisLattice turned = along_crystal_x(reference);
  const double edge = zone_edge(turned, kZ);
  // The K point of the cubic cell (edge sqrt 2 s): 3/4 of 2 pi sqrt 2 / (sqrt 2 s).
  EXPECT_NEAR(edge, 1.5 * M_PI / test::kContactDistance, 1e-9 * edge);
  EXPECT_NEAR(zone_edge(reference, kX), edge, 1e-9 * edge);
  const BlochParameters p = test::reference_parameters(GetParam());
  const Dispersion bar = compute_dispersion(turned.star, p, kZ, edge, 51);
  const Dispersion crystal = compute_dispersion(reference.star, p, kX, edge, 51);
  for (std::size_t i = 0; i < bar.k.size(); ++i) {
    const auto a = sorted_at(bar, i), b = sorted_at(crystal, i);
    for (int j = 0; j < kBranches; ++j) EXPECT_NEAR(a[j], b[j], 1e-9 * b.back()) << i;
  }
  const LongWaveSpeeds v = long_wave_speeds(turned.star, p, kZ);
  const LongWaveSpeeds w = long_wave_speeds(reference.star, p, kX);
  EXPECT_NEAR(v.p, w.p, 1e-9 * w.p);
  EXPECT_NEAR(v.s[0], w.s[0], 1e-9 * w.p);
  EXPECT_NEAR(v.s[1], w.s[1], 1e-9 * w.p);
}

INSTANTIATE_TEST_SUITE_P(KtOverKn, AlongX, ::testing::Values(0.0, 0.2));

TEST(AlongX, FrictionlessSlopesAreTheTensorSpeedsAlongTheBar) {
  // One particle per primitive cell (volume s^3 / sqrt 2, rho = m / volume): C from its
  // 6 bonds, one of each +-pair, as tests/lattice/dispersion_test does along z.
  const BravaisLattice turned = along_crystal_x(test::reference_lattice());
  const double s = test::kContactDistance, volume = s * s * s / std::sqrt(2.0);
  std::vector<double> branch;
  for (const Vec3& b : turned.star.bonds) branch.insert(branch.end(), {b.x, b.y, b.z});
  const std::vector<double> kn(6, test::kKn), kt(6, 0.0);
  const StiffnessTensor c = stiffness_tensor(branch, kn, kt, volume);
  const double rho = test::reference_parameters(0).mass / volume;
  const LongWaveSpeeds v = long_wave_speeds(turned.star, test::reference_parameters(0), kZ);
  EXPECT_NEAR(v.p, std::sqrt(c(2, 2, 2, 2) / rho), 1e-6 * v.p);
  // The two shear polarisations along x differ: u along y (bar x) and along z (bar y).
  EXPECT_NEAR(v.s[0], std::sqrt(std::min(c(2, 0, 2, 0), c(2, 1, 2, 1)) / rho), 1e-6 * v.p);
  EXPECT_NEAR(v.s[1], std::sqrt(std::max(c(2, 0, 2, 0), c(2, 1, 2, 1)) / rho), 1e-6 * v.p);
  EXPECT_GT(v.s[1] - v.s[0], 0.1 * v.s[0]);
}

}  // namespace
}  // namespace granwave
