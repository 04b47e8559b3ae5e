// Velocity Verlet: time reversibility, fixed particles, energy on a small bar.
#include "granwave/integrate/integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "granwave/packing/fcc_bar.hpp"
#include "granwave/sources/sources.hpp"

namespace granwave {
namespace {

Packing small_bar(bool periodic_z) {
  FccBarSpec spec;
  spec.layers = 20;
  spec.periodic = {true, true, periodic_z};
  spec.fixed_layers = periodic_z ? std::vector<int>{} : std::vector<int>{0, -1};
  return build_fcc_bar(spec);
}

TEST(Integrator, TimeReversible) {
  Packing bar = small_bar(true);
  ParticleStore& p = bar.particles;
  apply_velocity_pulse(p, 3, {0.002, 0.001, 0.01}, {0, 0, 0});
  const ParticleStore start = p;
  SerialCommunicator comm;
  Integrator integrator(LinearFrictionless{{1e5, 0.0}, {}}, {}, 2e-7, bar.box, 1e-4, comm);
  integrator.initialize(p, nullptr);
  for (int s = 0; s < 500; ++s) integrator.step(p, nullptr);
  // Moved measurably ...
  double moved = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    moved = std::max(moved, std::abs(p.r[2][i] - start.r[2][i]));
  EXPECT_GT(moved, 5e-8);
  // ... and back: reverse the velocities and integrate as long again.
  for (int d = 0; d < 3; ++d)
    for (std::size_t i = 0; i < p.size(); ++i) p.v[d][i] = -p.v[d][i];
  for (int s = 0; s < 500; ++s) integrator.step(p, nullptr);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(p.r[d][i], start.r[d][i], 1e-15) << "particle " << i;
      EXPECT_NEAR(p.v[d][i], -start.v[d][i], 1e-12) << "particle " << i;
    }
}

TEST(Integrator, FixedParticlesStayPut) {
  Packing bar = small_bar(false);
  ParticleStore& p = bar.particles;
  apply_velocity_pulse(p, 1, {0, 0, 0.01}, {0, 0, 0});
  const ParticleStore start = p;
  SerialCommunicator comm;
  Integrator integrator(LinearFrictional{{1e5, 0.0}, {2e4, 0.0, 0.5, 0.5}}, {}, 2e-7, bar.box, 1e-4,
                        comm);
  integrator.initialize(p, nullptr);
  for (int s = 0; s < 200; ++s) integrator.step(p, nullptr);
  bool some_moved = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i]) {
      for (int d = 0; d < 3; ++d) EXPECT_EQ(p.r[d][i], start.r[d][i]);
      EXPECT_EQ(p.v[2][i], 0.0);
    } else if (p.r[2][i] != start.r[2][i]) {
      some_moved = true;
    }
  }
  EXPECT_TRUE(some_moved);
  EXPECT_EQ(integrator.steps(), 200);
}

TEST(Integrator, StaticFccBarStaysInEquilibrium) {
  // Equal overlaps everywhere: the interior feels zero net force (to rounding).
  Packing bar = small_bar(true);
  SerialCommunicator comm;
  Integrator integrator(LinearFrictionless{{1e5, 0.0}, {}}, {}, 2e-7, bar.box, 1e-4, comm);
  integrator.initialize(bar.particles, nullptr);
  for (std::size_t i = 0; i < bar.particles.size(); ++i)
    for (int d = 0; d < 3;
         ++d)  // Rounding of absolute positions (ulp(z) k_n ~ 4e-13 N) against 0.1 N per contact.
      EXPECT_NEAR(bar.particles.f[d][i], 0.0, 1e-11 * 0.1);
  EXPECT_EQ(integrator.contacts().count_touching(), 12 * bar.particles.size());
}

TEST(Integrator, BackgroundDampingRemovesEnergy) {
  Packing bar = small_bar(true);
  ParticleStore& p = bar.particles;
  apply_velocity_pulse(p, 3, {0, 0, 0.01}, {0, 0, 5.0});
  SerialCommunicator comm;
  Integrator integrator(LinearFrictional{{1e5, 0.0}, {2e4, 0.0, 0.5, 0.5}}, {0.05, 0.05}, 2e-7,
                        bar.box, 1e-4, comm);
  integrator.initialize(p, nullptr);
  auto kinetic = [&] {
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int d = 0; d < 3; ++d)
        e += 0.5 * p.mass[i] * p.v[d][i] * p.v[d][i] + 0.5 * p.inertia[i] * p.w[d][i] * p.w[d][i];
    return e;
  };
  const double e0 = kinetic();
  for (int s = 0; s < 3000; ++s) integrator.step(p, nullptr);
  EXPECT_LT(kinetic(), 0.2 * e0);
}

}  // namespace
}  // namespace granwave
