// The force residual of a relaxation (granwave/integrate/force_residual.hpp) on states with
// known forces: the FCC bar at t = 0 (every particle balanced, every contact at the overlap
// delta), one particle moved off its site, and hand-set torques.
#include "granwave/integrate/force_residual.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "granwave/integrate/integrator.hpp"
#include "granwave/packing/fcc_bar.hpp"

namespace granwave {
namespace {

constexpr double kKn = 1e5, kRadius = 1e-3, kOverlap = 1e-6;

Packing bar(int layers = 12) {
  FccBarSpec spec;
  spec.layers = layers;
  return build_fcc_bar(spec);
}

ForceResidual residual_of(Packing& b, BackgroundDamping damping = {}) {
  SerialCommunicator comm;
  Integrator integrator(LinearFrictionless{{kKn, 0.0}, {}}, damping, 2e-7, b.box, 1e-4, comm);
  ContactRecord record;
  integrator.initialize(b.particles, &record);
  return force_residual(b.particles, record, damping, comm);
}

// sum_c f (a'_lo + a'_hi) / sum_c (a_lo + a_hi) with f = k_n delta, a' = a - delta/2.
double regular_mean_force() { return kKn * kOverlap * (2 * kRadius - kOverlap) / (2 * kRadius); }

std::size_t interior_particle(const ParticleStore& p, int layer) {
  for (std::size_t i = 0; i < p.n_local(); ++i)
    if (p.layer[i] == layer) return i;
  return 0;
}

TEST(ForceResidual, RegularBarIsAtRest) {
  Packing b = bar();
  const ForceResidual r = residual_of(b);
  EXPECT_NEAR(r.mean_force, regular_mean_force(), 1e-12 * regular_mean_force());
  EXPECT_LT(r.force, 1e-9);
  EXPECT_EQ(r.torque, 0.0);
}

TEST(ForceResidual, DisplacedParticleFeelsFourSpringsWorth) {
  // Moved by u along z, a particle with the 12 FCC neighbours feels k_n u sum_c n_z^2 =
  // 4 k_n u (8 neighbours at n_z^2 = 1/2), less the turn of the 12 prestressed contact
  // forces f_0 = k_n delta: (f_0 / l) u sum_c (1 - n_z^2) = 8 (f_0 / l) u, l = 2a - delta.
  // Each neighbour feels at most k_n u / sqrt 2.
  Packing b = bar();
  const double u = 1e-9;
  b.particles.r[2][interior_particle(b.particles, 6)] += u;
  const ForceResidual r = residual_of(b);
  const double stiffness = 4 * kKn - 8 * kKn * kOverlap / (2 * kRadius - kOverlap);
  EXPECT_NEAR(r.force, stiffness * u / regular_mean_force(), 1e-5 * r.force);
}

TEST(ForceResidual, DampingDoesNotCount) {
  // Moving particles feel -gamma_b v as well; the residual is that of the contacts alone.
  Packing a = bar(), b = bar();
  for (Packing* p : {&a, &b}) {
    p->particles.r[2][interior_particle(p->particles, 5)] += 1e-9;
    for (std::size_t i = 0; i < p->particles.n_local(); ++i)
      if (!p->particles.fixed[i]) p->particles.v[0][i] = 1e-3 * static_cast<double>(i % 7);
  }
  const ForceResidual undamped = residual_of(a), damped = residual_of(b, {0.1, 0.0});
  EXPECT_NEAR(damped.force, undamped.force, 1e-9 * undamped.force);
  EXPECT_GT(damped.force, 0.0);
}

TEST(ForceResidual, TorquePerRadiusOfMobileParticlesOnly) {
  Packing b = bar();
  SerialCommunicator comm;
  Integrator integrator(LinearFrictionless{{kKn, 0.0}, {}}, {}, 2e-7, b.box, 1e-4, comm);
  ContactRecord record;
  ParticleStore& p = b.particles;
  integrator.initialize(p, &record);
  std::size_t fixed = 0, mobile = interior_particle(p, 6);
  while (!p.fixed[fixed]) ++fixed;
  p.t[0][mobile] = 3e-9, p.t[1][mobile] = 4e-9;  // |T| = 5e-9 N m
  p.t[2][fixed] = 1.0;                           // a wall's torque is not a residual
  const ForceResidual r = force_residual(p, record, {}, comm);
  EXPECT_NEAR(r.torque, 5e-9 / (kRadius * regular_mean_force()), 1e-12);
  EXPECT_LT(r.force, 1e-9);
}

}  // namespace
}  // namespace granwave
