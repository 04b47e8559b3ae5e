// Walls in the integrator: an elastic bounce off a fixed wall (momentum reversed, the
// linear contact's duration), and a pressure-controlled wall holding its target pressure
// on an FCC block to 1 % (the force reaching the fixed wall opposite as well).
#include "granwave/integrate/walls.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "granwave/integrate/integrator.hpp"
#include "granwave/packing/fcc_bar.hpp"

namespace granwave {
namespace {

WallSpec wall(const char* name, int axis, bool upper, double position, AnyContactLaw law) {
  WallSpec s;
  s.name = name;
  s.axis = axis;
  s.upper = upper;
  s.position = position;
  s.law = law;
  return s;
}

TEST(Walls, AParticleBouncesElasticallyOffAFixedWall) {
  ParticleStore p;
  ParticleSpec one;
  one.radius = 1e-3;
  one.density = 2000.0;
  one.position = {0.0, 0.0, 1.01e-3};  // 1e-5 m above the wall
  one.velocity = {0.0, 0.0, -0.1};
  p.add_local(one);
  const double kn = 1e5;
  const LinearFrictionless law{{kn, 0.0}, {}};
  SerialCommunicator comm;
  Box box{{-5e-3, -5e-3, 0.0}, {5e-3, 5e-3, 5e-3}, {false, false, false}};
  const double dt = 1e-8;
  Integrator integrator(law, {}, dt, box, 1e-4, comm);
  integrator.set_walls(WallSet({wall("z_lower", 2, false, 0.0, law)}));
  p.set_attached_columns(integrator.walls().history_columns());
  integrator.initialize(p, nullptr);
  long first_touch = -1, last_touch = -1;
  double largest_wall_force = 0.0;
  for (long s = 1; s <= 20000; ++s) {
    integrator.step(p, nullptr);
    if (integrator.walls().state(0).contacts > 0) {
      if (first_touch < 0) first_touch = s;
      last_touch = s;
    }
    largest_wall_force = std::min(largest_wall_force, integrator.walls().state(0).force[2]);
  }
  ASSERT_GT(first_touch, 0);
  // Rebound at the incoming speed (no dissipation) ...
  EXPECT_NEAR(p.v[2][0], 0.1, 1e-6);
  // ... after a contact of pi sqrt(m / kn) (the wall's reduced mass is the particle's).
  const double t_c = std::numbers::pi * std::sqrt(p.mass[0] / kn);
  EXPECT_NEAR((last_touch - first_touch + 1) * dt, t_c, 2.0 * dt);
  // The wall was pushed down by the peak force m v omega.
  EXPECT_NEAR(-largest_wall_force, p.mass[0] * 0.1 * std::sqrt(kn / p.mass[0]),
              1e-3 * p.mass[0] * 0.1 * std::sqrt(kn / p.mass[0]));
}

TEST(Walls, APressureWallHoldsItsTargetOnAPacking) {
  FccBarSpec spec;
  spec.nx = 4;
  spec.ny = 4;
  spec.layers = 12;
  spec.fixed_layers = {};
  spec.periodic = {true, true, false};
  Packing bar = build_fcc_bar(spec);
  ParticleStore& p = bar.particles;
  double bottom = 1e9, top = -1e9;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    bottom = std::min(bottom, p.r[2][i] - p.radius[i]);
    top = std::max(top, p.r[2][i] + p.radius[i]);
  }
  const LinearFrictionless law{{1e5, 0.0}, {}};
  const double area = bar.box.length(0) * bar.box.length(1);
  const double pressure = 1.6 / area;  // 0.1 N a particle: overlaps of order 1e-6 m
  WallSpec pushing = wall("z_upper", 2, true, top, law);
  pushing.control = WallControl::pressure;
  pushing.pressure = pressure;
  pushing.mass = 16.0 * p.mass[0];
  pushing.damping = 8.0;
  SerialCommunicator comm;
  Integrator integrator(law, {0.5, 0.0}, 2e-7, bar.box, 1e-4, comm);
  integrator.set_walls(WallSet({wall("z_lower", 2, false, bottom, law), pushing}));
  p.set_attached_columns(integrator.walls().history_columns());
  integrator.initialize(p, nullptr);
  for (int s = 0; s < 30000; ++s) integrator.step(p, nullptr);
  const WallSet& walls = integrator.walls();
  EXPECT_DOUBLE_EQ(walls.state(1).area, area);
  EXPECT_NEAR(walls.stress(1), pressure, 0.01 * pressure);
  // The packing passes the load on to the fixed wall.
  EXPECT_NEAR(walls.stress(0), pressure, 0.01 * pressure);
  EXPECT_DOUBLE_EQ(walls.state(1).target_pressure, pressure);
  // It moved to where the packing's overlaps (1e-6 m in the lattice, now the load's)
  // balance the target, and came to rest there.
  EXPECT_GT(std::abs(walls.state(1).position - top), 1e-7);
  EXPECT_LT(std::abs(walls.state(1).velocity), 1e-6);
}

TEST(Walls, ACosineStepMovesTheWallByItsAmplitude) {
  const LinearFrictionless law{{1e5, 0.0}, {}};
  WallSpec step = wall("x_upper", 0, true, 1.0, law);
  step.control = WallControl::cosine_step;
  step.amplitude = 1e-4;
  step.period = 1e-3;
  WallSet walls({step});
  walls.move(0.5e-3, 1e-6);
  EXPECT_NEAR(walls.state(0).position, 1.0 - 0.5e-4, 1e-15);  // half way at T/2, inward = -x
  walls.move(2e-3, 1e-6);
  EXPECT_DOUBLE_EQ(walls.state(0).position, 1.0 - 1e-4);
  EXPECT_EQ(walls.state(0).velocity, 0.0);
  walls.set_clock_running(false);  // a relaxation holds the schedule at t = 0
  walls.move(0.5e-3, 1e-6);
  EXPECT_DOUBLE_EQ(walls.state(0).position, 1.0);
}

}  // namespace
}  // namespace granwave
