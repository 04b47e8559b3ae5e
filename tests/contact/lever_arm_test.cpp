// contact.lever_arm: the arm of the spin velocity and the torque ends at the contact point
// (a - delta/2) or at the full radius (LAMMPS's convention).
#include <gtest/gtest.h>

#include <vector>

#include "granwave/contact/laws.hpp"
#include "two_body.hpp"

namespace granwave {
namespace {

constexpr double kRadius = 1e-3, kOverlap = 1e-6, kKn = 1e5, kKt = 2e4, kDt = 1e-7;

// lo on top of hi along z, spinning about y: its surface at the contact moves along -x at
// a' w_y, so after one step the spring is -a' w_y dt along x.
PairOutput spun_pair(LeverArm arm, double* spring_x) {
  LinearFrictional law{{kKn, 0.0}, {kKt, 0.0, 10.0, 10.0}, lever_overlap_share(arm)};
  test::Body lo = test::sphere(kRadius, 2000), hi = test::sphere(kRadius, 2000);
  lo.r[2] = 2 * kRadius - kOverlap;
  lo.w[1] = 3.0;
  std::vector<double> h(LinearFrictional::history_size, 0.0);
  const PairOutput c = evaluate_pair(law, test::pair_input(lo, hi), h.data(), kDt);
  *spring_x = h[0];
  return c;
}

TEST(LeverArm, ContactPointIsTheCorrectedRadius) {
  double spring = 0.0;
  const PairOutput c = spun_pair(LeverArm::contact_point, &spring);
  const double arm = kRadius - 0.5 * kOverlap;
  EXPECT_DOUBLE_EQ(c.lever_self, arm);
  EXPECT_DOUBLE_EQ(c.lever_other, arm);
  EXPECT_DOUBLE_EQ(spring, -arm * 3.0 * kDt);
  EXPECT_DOUBLE_EQ(c.tangential[0], kKt * arm * 3.0 * kDt);
}

TEST(LeverArm, RadiusIsTheFullRadius) {
  double spring = 0.0;
  const PairOutput c = spun_pair(LeverArm::radius, &spring);
  EXPECT_EQ(c.lever_self, kRadius);
  EXPECT_EQ(c.lever_other, kRadius);
  EXPECT_DOUBLE_EQ(spring, -kRadius * 3.0 * kDt);
  EXPECT_DOUBLE_EQ(c.tangential[0], kKt * kRadius * 3.0 * kDt);
  // The torque on lo, -a n x f_t with n = +z and f_t along +x, points along -y.
  double torque[3];
  contact_torque(c, c.lever_self, torque);
  EXPECT_DOUBLE_EQ(torque[1], -kRadius * c.tangential[0]);
}

TEST(LeverArm, NamesOfTheInput) {
  EXPECT_EQ(lever_arm_named("radius"), LeverArm::radius);
  EXPECT_EQ(lever_arm_named("contact_point"), LeverArm::contact_point);
  EXPECT_EQ(lever_overlap_share(LeverArm::contact_point), 0.5);
  EXPECT_EQ(lever_overlap_share(LeverArm::radius), 0.0);
}

}  // namespace
}  // namespace granwave
