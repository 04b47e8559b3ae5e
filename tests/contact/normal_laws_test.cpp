// Hertz and Luding normal laws: force, energy and the branches of the hysteresis.
#include <gtest/gtest.h>

#include <cmath>

#include "granwave/contact/laws.hpp"

namespace granwave {
namespace {

TEST(HertzNormal, ForceEnergyStiffness) {
  const HertzNormal hertz{4.5e7, 0.0};
  const double delta = 1e-6;
  const NormalResult r = hertz.force(delta, 0.0, 5e-4, nullptr);
  EXPECT_NEAR(r.force, 4.5e7 * std::pow(delta, 1.5), 1e-15);
  EXPECT_NEAR(r.energy, 0.4 * 4.5e7 * std::pow(delta, 2.5), 1e-22);
  EXPECT_NEAR(r.stiffness, 1.5 * 4.5e7 * std::sqrt(delta), 1e-6);
  // The energy is the integral of the force: check by a finite difference.
  const double h = 1e-10;
  const double slope = (hertz.force(delta + h, 0, 5e-4, nullptr).energy -
                        hertz.force(delta - h, 0, 5e-4, nullptr).energy) /
                       (2 * h);
  EXPECT_NEAR(slope, r.force, 1e-6 * r.force);
}

class LudingBranches : public ::testing::Test {
 protected:
  // delta_p = k2/(k2-k1) phi_f 2 a_ij = 2 * 0.05 * 1e-3 = 1e-4 for a_ij = 5e-4.
  LudingNormal law{5e4, 1e5, 2e4, 0.05, 0.0};
  double a_ij = 5e-4;
  double history[1] = {0.0};
  double force(double delta) { return law.force(delta, 0.0, a_ij, history).force; }
};

TEST_F(LudingBranches, FirstLoadingFollowsK1) {
  EXPECT_DOUBLE_EQ(law.plastic_limit(a_ij), 1e-4);
  EXPECT_DOUBLE_EQ(force(1e-5), 5e4 * 1e-5);
  EXPECT_DOUBLE_EQ(force(2e-5), 5e4 * 2e-5);
  EXPECT_DOUBLE_EQ(history[0], 2e-5);
}

TEST_F(LudingBranches, UnloadingIsStifferAndLeavesAPlasticOverlap) {
  force(1e-5);
  force(2e-5);  // delta_max = 2e-5 = delta_p / 5
  const double k_star = 5e4 + (1e5 - 5e4) * 0.2;
  const double delta_0 = (1 - 5e4 / k_star) * 2e-5;
  EXPECT_NEAR(force(1.5e-5), k_star * (1.5e-5 - delta_0), 1e-12);
  EXPECT_NEAR(force(delta_0), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(history[0], 2e-5);  // unloading keeps the maximum
  // Reloading up the same branch returns to the k1 line at delta_max.
  EXPECT_NEAR(force(2e-5), 5e4 * 2e-5, 1e-12);
}

TEST_F(LudingBranches, AdhesiveLimitIsMinusKcDelta) {
  force(5e-5);  // load, then pull back far below the force-free overlap
  const double pulled = force(5e-6);
  EXPECT_NEAR(pulled, -2e4 * 5e-6, 1e-12);
  // The branch moved: the new (smaller) delta_max puts (5e-6, -kc 5e-6) on the un/reloading line.
  const double k_star = law.unloading_stiffness(history[0], 1e-4);
  const double delta_0 = (1 - 5e4 / k_star) * history[0];
  EXPECT_NEAR(k_star * (5e-6 - delta_0), -2e4 * 5e-6, 1e-12);
  EXPECT_LT(history[0], 5e-5);  // the branch slid down the adhesive line
}

TEST_F(LudingBranches, BeyondThePlasticLimitTheUnloadingStiffnessIsK2) {
  force(2e-4);
  EXPECT_DOUBLE_EQ(law.unloading_stiffness(history[0], 1e-4), 1e5);
  const NormalResult r = law.force(1.9e-4, 0.0, a_ij, history);
  EXPECT_DOUBLE_EQ(r.stiffness, 1e5);
  EXPECT_GE(r.coulomb, 0.0);  // friction sees f + kc delta >= 0
}

}  // namespace
}  // namespace granwave
