// A particle against a planar wall: Luding's cycle by hand with the wall's reduced radius
// a_i, the break that forgets delta_max, the normal's direction for both sides, and the
// Coulomb limit of a sliding contact.
#include "granwave/contact/wall_pair.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "granwave/contact/laws.hpp"

namespace granwave {
namespace {

constexpr double kRadius = 5e-6;

WallPairInput at_overlap(double delta, bool upper = false) {
  WallPairInput in;
  in.axis = 2;
  in.sign = upper ? -1.0 : 1.0;
  in.height = kRadius - delta;
  in.radius = kRadius;
  for (int d = 0; d < 3; ++d) in.v[d] = in.w[d] = 0.0;
  return in;
}

TEST(WallPair, LudingCycleWithTheWallsReducedRadius) {
  // k1 = 250, k2 = 500, kc = 100 N/m, phi_f = 0.05: against a wall the reduced radius is
  // a, so delta_p = k2 / (k2 - k1) * phi_f * 2 a = 1e-6 m.
  const LudingFrictionless law{{250.0, 500.0, 100.0, 0.05, 0.0}, {}};
  double delta_max = 0.0;
  const auto force_at = [&](double delta) {
    const PairOutput out = evaluate_wall_pair(law, at_overlap(delta), History(&delta_max), 1e-9);
    return out.force[2];
  };
  // Virgin loading: k1 delta, delta_max follows.
  // (Within round-off: the overlap comes back from a height a - delta.)
  EXPECT_NEAR(force_at(0.4e-6), 250.0 * 0.4e-6, 1e-16);
  EXPECT_NEAR(delta_max, 0.4e-6, 1e-18);
  // Unloading on k* = k1 + (k2 - k1) 0.4 = 350 N/m, force-free at (1 - 250/350) 0.4e-6.
  const double delta_0 = (1.0 - 250.0 / 350.0) * 0.4e-6;
  EXPECT_NEAR(force_at(0.2e-6), 350.0 * (0.2e-6 - delta_0), 1e-16);
  EXPECT_NEAR(delta_max, 0.4e-6, 1e-18);
  // Further out the branch would pull harder than kc delta: held at -kc delta, and
  // delta_max moves so that the branch passes through that point.
  EXPECT_NEAR(force_at(0.05e-6), -100.0 * 0.05e-6, 1e-16);
  EXPECT_LT(delta_max, 0.4e-6);
  const double k_star = 250.0 + 250.0 * delta_max / 1e-6;
  EXPECT_NEAR(k_star * (0.05e-6 - (1.0 - 250.0 / k_star) * delta_max), -100.0 * 0.05e-6, 1e-16);
  // Apart: no force, and the contact forgets its past ...
  EXPECT_EQ(force_at(-0.01e-6), 0.0);
  EXPECT_EQ(delta_max, 0.0);
  // ... so a new contact loads on k1 again (the old branch would give k* (delta - delta_0)).
  EXPECT_NEAR(force_at(0.2e-6), 250.0 * 0.2e-6, 1e-16);
}

TEST(WallPair, TheForcePointsAwayFromEitherWall) {
  const LinearFrictionless law{{1e3, 0.0}, {}};
  double unused = 0.0;
  const PairOutput lower = evaluate_wall_pair(law, at_overlap(1e-8), History(&unused), 1e-9);
  const PairOutput upper = evaluate_wall_pair(law, at_overlap(1e-8, true), History(&unused), 1e-9);
  EXPECT_NEAR(lower.force[2], 1e3 * 1e-8, 1e-16);
  EXPECT_EQ(upper.force[2], -lower.force[2]);
  EXPECT_EQ(lower.force[0], 0.0);
  EXPECT_NEAR(lower.overlap, 1e-8, 1e-19);
  // The contact point is on the wall: lever a - delta (the law's contact-point arm).
  EXPECT_NEAR(lower.lever_self, kRadius - 1e-8, 1e-19);
}

TEST(WallPair, ASlidingContactIsHeldAtTheCoulombLimit) {
  // kn = 1e3, kt = 200, mu = 0.5; the particle slides along x over a moving wall.
  const LinearFrictional law{{1e3, 0.0}, {200.0, 0.0, 0.5, 0.5}};
  double history[4] = {0.0, 0.0, 0.0, 0.0};
  WallPairInput in = at_overlap(1e-8);
  in.v[0] = 1.0;
  const double dt = 1e-7;  // 1e-7 m of slip: kt xi = 2e-5 N > mu kn delta = 5e-6 N
  const PairOutput out = evaluate_wall_pair(law, in, History(history, 1), dt);
  EXPECT_NEAR(out.force[0], -0.5 * 1e3 * 1e-8, 1e-18);
  EXPECT_EQ(history[3], 1.0);  // sliding
  // The spring shortened to the limit: kt |xi| = mu f_n.
  EXPECT_NEAR(200.0 * std::abs(history[0]), 0.5 * 1e3 * 1e-8, 1e-18);
  // A spinning particle on a resting wall slides the other way: v_t = a' n x w.
  WallPairInput spin = at_overlap(1e-8);
  spin.w[1] = 1e5;  // n = +z, w along y: n x (a' w) points along -x
  double h2[4] = {0.0, 0.0, 0.0, 0.0};
  const PairOutput spun = evaluate_wall_pair(law, spin, History(h2, 1), dt);
  EXPECT_GT(spun.force[0], 0.0);
}

}  // namespace
}  // namespace granwave
