// The self-monitor's checks on synthetic states: a chain of spheres along z whose values
// the tests break one at a time.
#include "granwave/simulation/run_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "granwave/config/input.hpp"
#include "granwave/neighbor/neighbor_list.hpp"

namespace granwave {
namespace {

constexpr double kRadius = 1e-3, kOverlap = 1e-6, kDt = 2e-7;

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

// Five spheres in a line along z, neighbours overlapping by kOverlap, ids 10, 11, ...
ParticleStore chain() {
  ParticleStore p;
  for (int i = 0; i < 5; ++i) {
    ParticleSpec s;
    s.id = 10 + i;
    s.layer = i;
    s.radius = kRadius;
    s.density = 2000.0;
    s.position = {0.0, 0.0, i * (2 * kRadius - kOverlap)};
    s.velocity = {0.0, 0.0, 0.01};
    p.add_local(s);
  }
  return p;
}

Box big_box() { return Box{{-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}, {false, false, false}}; }

MonitorLimits limits() {
  MonitorLimits l;
  l.min_radius = kRadius;
  return l;
}

MonitorBreach check(const ParticleStore& p) {
  ContactList contacts;
  build_brute_force(p, big_box(), 0.1 * kRadius, contacts);
  const PairPlan plan = plan_pairs(p, contacts);
  return check_particles(p, &plan, kDt, limits());
}

TEST(RunMonitor, APhysicalStateHasNoBreach) {
  EXPECT_FALSE(check(chain()));
  EXPECT_FALSE(check_energy(1.0e-3 * 1.05, 1.0e-3, limits()));  // within the 10 %
  EXPECT_FALSE(check_energy(0.0, 0.0, limits()));               // a bar at rest
  // A cohesive packing at rest has negative energy: the bound is 10 % of its size above.
  EXPECT_FALSE(check_energy(-1.0e-3, -1.0e-3, limits()));
  EXPECT_FALSE(check_energy(-1.0e-3 * 0.95, -1.0e-3, limits()));
  EXPECT_TRUE(check_energy(-1.0e-3 * 0.89, -1.0e-3, limits()));
}

TEST(RunMonitor, NonFiniteValuesComeFirstSmallestIdAmongEqual) {
  ParticleStore p = chain();
  p.f[0][3] = std::numeric_limits<double>::quiet_NaN();
  p.v[2][4] = std::numeric_limits<double>::infinity();
  p.v[1][2] = -std::numeric_limits<double>::infinity();
  p.r[2][1] += 1.5 * kRadius;  // also a deep overlap, which ranks after them
  MonitorBreach b = check(p);
  EXPECT_EQ(b.quantity, MonitorQuantity::velocity);
  EXPECT_EQ(b.particle, 12);
  p.r[0][4] = std::numeric_limits<double>::quiet_NaN();
  b = check(p);
  EXPECT_EQ(b.quantity, MonitorQuantity::position);
  EXPECT_EQ(b.particle, 14);
  EXPECT_TRUE(Contains(breach_text(b), "position of particle 14 = nan"));
}

TEST(RunMonitor, AStepOfATenthOfTheRadiusIsAPassThrough) {
  ParticleStore p = chain();
  const double bound = 0.1 * kRadius;
  p.v[0][2] = 0.99 * bound / kDt;  // just below
  EXPECT_FALSE(check(p));
  p.v[0][3] = 1.01 * bound / kDt;
  const MonitorBreach b = check(p);
  EXPECT_EQ(b.quantity, MonitorQuantity::step_displacement);
  EXPECT_EQ(b.particle, 13);
  EXPECT_NEAR(b.value, 1.01 * bound, 1e-6 * bound);  // with its v_z of 0.01 m/s
  EXPECT_DOUBLE_EQ(b.bound, bound);
}

TEST(RunMonitor, TheDeepestOverlapBeyondATenthOfTheSmallerRadius) {
  ParticleStore p = chain();
  // Particle 12 moves down: 0.05 a into 11 is allowed, 0.12 a is not.
  p.r[2][2] -= 0.05 * kRadius;
  EXPECT_FALSE(check(p));
  p.r[2][2] -= 0.07 * kRadius;
  p.r[2][4] -= 0.11 * kRadius;  // 13 and 14, less deep
  const MonitorBreach b = check(p);
  EXPECT_EQ(b.quantity, MonitorQuantity::overlap);
  EXPECT_EQ(b.particle, 11);
  EXPECT_EQ(b.partner, 12);
  EXPECT_NEAR(b.value, 0.12 + kOverlap / kRadius, 1e-9);
  EXPECT_TRUE(Contains(breach_text(b), "overlap / smaller radius of particle 11 with particle 12"));
}

TEST(RunMonitor, CentresThatPassedThroughEachOtherAreAnOverlap) {
  ParticleStore p = chain();
  p.r[2][1] = p.r[2][2] + 0.1 * kRadius;  // 11 jumped nearly onto 12
  const MonitorBreach b = check(p);
  EXPECT_EQ(b.quantity, MonitorQuantity::overlap);
  EXPECT_GT(b.value, 1.5);
}

TEST(RunMonitor, EnergyBoundIsTenPercentAboveTheStartPlusAFloor) {
  const double e0 = 6.7e-9;
  EXPECT_FALSE(check_energy(1.0999 * e0, e0, limits()));
  const MonitorBreach b = check_energy(1.1001 * e0, e0, limits());
  EXPECT_EQ(b.quantity, MonitorQuantity::energy);
  EXPECT_DOUBLE_EQ(b.bound, 1.1 * e0 + limits().energy_floor);
  EXPECT_TRUE(check_energy(std::numeric_limits<double>::infinity(), e0, limits()));
  EXPECT_TRUE(check_energy(std::numeric_limits<double>::quiet_NaN(), e0, limits()));
  EXPECT_TRUE(check_energy(1e-19, 0.0, limits()));  // above the floor of a bar at rest
}

TEST(RunMonitor, TheFirstEnergyOfAStageIsItsReference) {
  RunMonitor monitor(limits());
  monitor.start("relaxation");
  EXPECT_FALSE(monitor.energy(1.0));
  EXPECT_FALSE(monitor.energy(1.05));
  EXPECT_TRUE(monitor.energy(1.2));
  monitor.start("run");  // a new reference
  EXPECT_FALSE(monitor.energy(1.2));
  EXPECT_TRUE(monitor.energy(std::numeric_limits<double>::infinity()));
  monitor.start("run");
  EXPECT_TRUE(monitor.energy(std::numeric_limits<double>::quiet_NaN()));  // even as reference
}

TEST(RunMonitor, AResumedStageKeepsItsFirstRunsReference) {
  RunMonitor monitor(limits());
  monitor.start("run");
  EXPECT_FALSE(monitor.reference());
  EXPECT_FALSE(monitor.energy(1.0));
  ASSERT_TRUE(monitor.reference());
  EXPECT_EQ(*monitor.reference(), 1.0);
  // Resumed with the saved reference: the first energy is checked, not taken.
  monitor.resume("run", 1.0);
  EXPECT_TRUE(monitor.energy(1.2));
  monitor.resume("run", 1.0);
  EXPECT_FALSE(monitor.energy(1.05));
  // A checkpoint without one (older files): the first energy after the resume is it.
  monitor.resume("run", std::nullopt);
  EXPECT_FALSE(monitor.energy(1.2));
  EXPECT_EQ(*monitor.reference(), 1.2);
}

TEST(RunMonitor, AgreementPicksByPrecedenceThenWorstThenSmallestId) {
  const MonitorBreach none, overlap_a{MonitorQuantity::overlap, 7, 8, 0.3, 0.1},
      overlap_b{MonitorQuantity::overlap, 2, 9, 0.2, 0.1},
      overlap_c{MonitorQuantity::overlap, 5, 6, 0.3, 0.1},
      step{MonitorQuantity::step_displacement, 40, -1, 2e-4, 1e-4},
      nan_force{MonitorQuantity::force, 30, -1, NAN, INFINITY},
      nan_velocity{MonitorQuantity::velocity, 31, -1, NAN, INFINITY},
      nan_velocity_low{MonitorQuantity::velocity, 3, -1, INFINITY, INFINITY};
  // Each vector is what the ranks found, in rank order; any order gives the same pick.
  const std::vector<MonitorBreach> deeper{overlap_b, none, overlap_a};
  EXPECT_EQ(first_breach(deeper).particle, 7);
  const std::vector<MonitorBreach> tie{overlap_a, overlap_c};
  EXPECT_EQ(first_breach(tie).particle, 5);
  const std::vector<MonitorBreach> tie_reversed{overlap_c, overlap_a};
  EXPECT_EQ(first_breach(tie_reversed).particle, 5);
  const std::vector<MonitorBreach> mixed{overlap_a, step, nan_force, none};
  EXPECT_EQ(first_breach(mixed).quantity, MonitorQuantity::force);
  const std::vector<MonitorBreach> velocities{nan_velocity, nan_force, nan_velocity_low};
  EXPECT_EQ(first_breach(velocities).particle, 3);
  const std::vector<MonitorBreach> nothing{none, none};
  EXPECT_FALSE(first_breach(nothing));
  SerialCommunicator comm;  // one rank: its own breach, through the collective's packing
  const MonitorBreach back = agree_on_breach(comm, overlap_a);
  EXPECT_EQ(back.quantity, MonitorQuantity::overlap);
  EXPECT_EQ(back.particle, 7);
  EXPECT_EQ(back.partner, 8);
  EXPECT_DOUBLE_EQ(back.value, 0.3);
  EXPECT_FALSE(agree_on_breach(comm, none));
}

TEST(RunMonitor, StoppedSaysStageStepTimeAndBreach) {
  const RunStopped stopped("run", 35, 7e-6, {MonitorQuantity::overlap, 3, 4, 0.25, 0.1});
  EXPECT_EQ(stopped.headline(), "run stopped at step 35 (t = 7e-06 s)");
  EXPECT_TRUE(Contains(stopped.what(),
                       "run stopped at step 35 (t = 7e-06 s): overlap / smaller "
                       "radius of particle 3 with particle 4 = 0.25 exceeds 0.1"));
}

TEST(RunMonitor, LudingAllowsItsPlasticOverlap) {
  Input input;
  input.contact.normal = "luding";
  input.contact.parameters["k1"] = 1e5;
  input.contact.parameters["k2"] = 5e5;
  input.contact.parameters["phi_f"] = 0.05;
  EXPECT_DOUBLE_EQ(monitor_limits(input, kRadius).overlap_fraction, 0.25);  // 4 phi_f k2/(k2-k1)
  input.contact.normal = "linear";
  EXPECT_DOUBLE_EQ(monitor_limits(input, kRadius).overlap_fraction, 0.1);
  EXPECT_DOUBLE_EQ(monitor_limits(input, kRadius).step_bound(), 0.1 * kRadius);
}

}  // namespace
}  // namespace granwave
