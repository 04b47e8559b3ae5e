// Group velocities d omega/dk along z of the tracked S and R_s branches (validation.md,
// "The S first lobe at k_t/k_n = 2"): up to k_t/k_n = 2 none exceeds the S branch's
// long-wave slope, so linear lattice theory carries no transverse signal faster than it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "lattice_fixture.hpp"

namespace granwave {
namespace {

const Vec3 kZ{0, 0, 1};

// Largest |d omega/dk| of the branch labelled `label` (central differences), and its k.
struct Fastest {
  double speed = 0.0, k = 0.0;
};

Fastest fastest(const Dispersion& d, const std::string& label) {
  Fastest out;
  for (int b = 0; b < kBranches; ++b) {
    if (d.labels[b] != label) continue;
    for (std::size_t i = 1; i + 1 < d.k.size(); ++i) {
      const double v =
          std::abs(d.omega_at(i + 1, b) - d.omega_at(i - 1, b)) / (d.k[i + 1] - d.k[i - 1]);
      if (v > out.speed) out = {v, d.k[i]};
    }
  }
  return out;
}

class GroupVelocity : public ::testing::TestWithParam<double> {};

TEST_P(GroupVelocity, NoTransverseBranchOutrunsTheShearSlope) {
  const BravaisLattice lattice = test::reference_lattice();
  const BlochParameters p = test::reference_parameters(GetParam());
  const Dispersion d = compute_dispersion(lattice.star, p, kZ, zone_edge(lattice, kZ), 4001);
  const double slope = long_wave_speeds(lattice.star, p, kZ).s[0];
  const Fastest s = fastest(d, "S"), r = fastest(d, "R_s");
  std::printf(
      "k_t/k_n = %.1f: S slope %.2f m/s, fastest S %.2f m/s (k %.0f rad/m), fastest R_s "
      "%.2f m/s (k %.0f rad/m)\n",
      GetParam(), slope, s.speed, s.k, r.speed, r.k);
  // The S branch is fastest at k -> 0 (its first point), to the differences' accuracy.
  EXPECT_LT(s.speed, slope * (1.0 + 1e-5));
  EXPECT_LT(s.k, 2.0 * d.k[1]);
  EXPECT_LT(r.speed, slope);
  // R_s is the fast one of the two away from k = 0: at k_t/k_n = 2 within 2 % of the slope.
  if (GetParam() == 2.0) EXPECT_GT(r.speed, 0.98 * slope);
}

INSTANTIATE_TEST_SUITE_P(KtOverKn, GroupVelocity, ::testing::Values(0.2, 1.0, 1.5, 2.0));

}  // namespace
}  // namespace granwave
