// The recorded moment (the layer stress) takes the arm to the contact point, a - delta/2,
// whichever lever arm the torques use (contact.lever_arm).
#include <gtest/gtest.h>

#include <cmath>

#include "granwave/integrate/integrator.hpp"

namespace granwave {
namespace {

constexpr double kRadius = 1e-3, kOverlap = 1e-6, kKn = 1e5, kKt = 2e4;

// Two spheres pressed together along z, the upper one sliding along x.
ParticleStore pressed_pair() {
  ParticleStore p;
  ParticleSpec lower;
  lower.radius = kRadius;
  lower.density = 2000;
  ParticleSpec upper = lower;
  upper.id = 1;
  upper.position = {0.0, 0.0, 2 * kRadius - kOverlap};
  upper.velocity = {0.01, 0.0, 0.0};
  p.add_local(lower);
  p.add_local(upper);
  return p;
}

// The lower sphere's moments from the force evaluation at t = 0 with the given lever arm.
ContactRecord moments(LeverArm arm) {
  ParticleStore p = pressed_pair();
  SerialCommunicator comm;
  const LinearFrictional law{{kKn, 0.0}, {kKt, 0.0, 10.0, 10.0}, lever_overlap_share(arm)};
  const Box box{{-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}, {false, false, false}};
  Integrator integrator(law, {}, 2e-7, box, 1e-4, comm);
  ContactRecord record;
  integrator.initialize(p, &record);
  return record;
}

TEST(StressArm, IsTheContactPointForEitherLeverArm) {
  const ContactRecord point = moments(LeverArm::contact_point);
  const ContactRecord radius = moments(LeverArm::radius);
  // zz: the branch (a - delta/2) up to the contact point times the normal force k_n delta
  // pushing the lower sphere down (the overlap, from rounded positions, to 1e-9).
  const double expected = -(kRadius - 0.5 * kOverlap) * kKn * kOverlap;
  EXPECT_NEAR(point.moment[2][0], expected, 1e-9 * std::abs(expected));
  for (int q = 0; q < 6; ++q) EXPECT_EQ(radius.moment[q][0], point.moment[q][0]) << "moment " << q;
}

}  // namespace
}  // namespace granwave
