// The t = 0 rule (physics.md 2): the force evaluation before the first step advances no
// tangential spring; the first step advances it by v_t dt once.
#include <gtest/gtest.h>

#include <cmath>

#include "granwave/integrate/integrator.hpp"

namespace granwave {
namespace {

// A light touch: the normal force, which pushes the spheres apart and turns with the
// normal as the upper one moves, stays a few 1e-7 of the tangential one.
constexpr double kRadius = 1e-3, kOverlap = 1e-10, kKn = 1e5, kKt = 2e4, kDt = 2e-7;
constexpr double kSpeed = 0.01;

// Two free spheres touching along z in a large box; the upper one slides along x.
ParticleStore sliding_pair() {
  ParticleStore p;
  ParticleSpec lower;
  lower.id = 0;
  lower.radius = kRadius;
  lower.density = 2000;
  ParticleSpec upper = lower;
  upper.id = 1;
  upper.layer = 1;
  upper.position = {0.0, 0.0, 2 * kRadius - kOverlap};
  upper.velocity = {kSpeed, 0.0, 0.0};
  p.add_local(lower);
  p.add_local(upper);
  return p;
}

Box big_box() { return Box{{-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}, {false, false, false}}; }

LinearFrictional sticking_law() { return {{kKn, 0.0}, {kKt, 0.0, 1e3, 1e3}}; }

// The spring of the pair as seen from its first list entry.
double spring_x(const ContactList& contacts) { return contacts.history[0]; }

// The pair, and an integrator that has evaluated its t = 0 forces.
class InitialSprings : public ::testing::Test {
 protected:
  InitialSprings() { integrator.initialize(p, nullptr); }
  Integrator new_integrator() { return {sticking_law(), {}, kDt, big_box(), 1e-4, comm}; }

  ParticleStore p = sliding_pair();
  SerialCommunicator comm;
  Integrator integrator = new_integrator();
  // Asked for anew after every step: the integrator hands the history back then.
  const ContactList& contacts() const { return integrator.contacts(); }
};

TEST_F(InitialSprings, TimeZeroLeavesNewSpringsAtZero) {
  ASSERT_EQ(contacts().count_touching(), 2u);
  for (double h : contacts().history) EXPECT_EQ(h, 0.0);
  EXPECT_EQ(p.f[0][0], 0.0);  // no tangential force before anything moved
  EXPECT_EQ(p.f[0][1], 0.0);
}

TEST_F(InitialSprings, FirstStepAdvancesTheSpringOnce) {
  integrator.step(p, nullptr);
  // Nothing pushed the pair along x before the step, so |v_t| = kSpeed throughout it.
  EXPECT_NEAR(std::abs(spring_x(contacts())), kSpeed * kDt, 1e-6 * kSpeed * kDt);
  // The upper sphere is held back by k_t v dt, not by twice that.
  EXPECT_NEAR(p.f[0][1], -kKt * kSpeed * kDt, 1e-6 * kKt * kSpeed * kDt);
}

TEST_F(InitialSprings, StoredSpringsAreKeptAtTimeZero) {
  for (int s = 0; s < 5; ++s) integrator.step(p, nullptr);
  const std::vector<double> stored = integrator.contacts().history;
  ASSERT_NE(spring_x(integrator.contacts()), 0.0);
  // As a run from a packing file starts: a new integrator on the saved state.
  Integrator second = new_integrator();
  second.adopt_contacts(integrator.contacts());
  second.initialize(p, nullptr);
  EXPECT_EQ(second.contacts().history, stored);
  // The force at t = 0 is the stored spring's, -k_t xi on lo.
  const double spring = spring_x(second.contacts());
  EXPECT_NEAR(p.f[0][0], -kKt * spring, 1e-6 * kKt * std::abs(spring));
}

}  // namespace
}  // namespace granwave
