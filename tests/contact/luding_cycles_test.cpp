// Luding's normal law over whole load-unload-reload cycles, against values worked out by
// hand from physics.md section 2. LAMMPS has no such law, so this replaces the LAMMPS
// cross-check for it (docs/crosscheck-lammps.md). normal_laws_test.cpp checks single
// branches; here the history carried from one cycle into the next is what is tested.
//
// Parameters, chosen so that every number below is a short decimal:
//   k1 = 1e5, k2 = 5e5, kc = 5e4 N/m, phi_f = 0.064, a_ij = 5e-4 m (two 1 mm spheres)
//   delta_p = k2/(k2-k1) phi_f 2 a_ij = 1.25 * 0.064 * 1e-3 = 8e-5 m
//   below delta_p: k*(dm) = k1 + c dm with c = (k2-k1)/delta_p = 5e9 N/m^2
//   delta_0 = (1 - k1/k*) dm
// The adhesive limit moves dm so that the k* branch passes through (delta, -kc delta):
//   k*(dm) (delta - (1 - k1/k*) dm) = -kc delta
//   below delta_p: c dm^2 - c delta dm - (k1+kc) delta = 0,
//     dm = (c delta + sqrt(c^2 delta^2 + 4 c (k1+kc) delta)) / (2c)
//   at or beyond delta_p (k* = k2): dm = (k2+kc) delta/(k2-k1)
#include <gtest/gtest.h>

#include <cmath>

#include "granwave/contact/luding_normal.hpp"

namespace granwave {
namespace {

constexpr double kA = 5e-4;     // reduced radius a_ij
constexpr double kRel = 1e-12;  // relative tolerance on forces, overlaps, stiffnesses
constexpr double kForce = 1.0;  // force scale (N) for forces that are zero by hand

struct Step {
  double delta;      // overlap applied
  double force;      // f_hys by hand
  double delta_max;  // history after the step
  double k_star;     // un/reloading stiffness after the step
};

// One cycle history, each step worked out in the comment before it.
constexpr Step kCycle[] = {
    // Virgin loading from dm = 0: k* = k1, delta_0 = 0, so k*(delta-0) = k1 delta: f = k1 delta.
    {1e-5, 1.0, 1e-5, 1.5e5},  // k* = 1e5 + 5e9 * 1e-5
    // From dm = 1e-5 (k* = 1.5e5, delta_0 = 1e-5/3): k*(2e-5 - delta_0) = 2.5 >= k1 delta = 2:
    // still virgin, f = 2, dm = 2e-5, k* = 1e5 + 5e9 * 2e-5 = 2e5, delta_0 = 1e-5.
    {2e-5, 2.0, 2e-5, 2e5},
    // Unloading on k* = 2e5: 2e5 (1.5e-5 - 1e-5) = 1 (between -kc delta = -0.75 and k1 delta).
    {1.5e-5, 1.0, 2e-5, 2e5},
    // The force-free overlap delta_0 = 1e-5: f = 0; the plastic overlap stays.
    {1e-5, 0.0, 2e-5, 2e5},
    // 2e5 (5e-6 - 1e-5) = -1 <= -kc delta = -0.25: adhesive limit, f = -0.25. New dm from
    // c delta = 2.5e4: (2.5e4 + sqrt(6.25e8 + 1.5e10)) / 1e10 = (2.5e4 + 1.25e5)/1e10 = 1.5e-5;
    // k* = 1.75e5, delta_0 = (0.75/1.75) 1.5e-5 = 4.5e-5/7.
    {5e-6, -0.25, 1.5e-5, 1.75e5},
    // Further out: 1.75e5 (2.5e-6 - 4.5e-5/7) = -0.6875 <= -0.125: adhesive again, f = -0.125.
    // c delta = 1.25e4: dm = (1.25e4 + sqrt(1.5625e8 + 7.5e9))/1e10 = (1.25e4 + 8.75e4)/1e10 =
    // 1e-5;
    // k* = 1.5e5, delta_0 = 1e-5/3.
    {2.5e-6, -0.125, 1e-5, 1.5e5},
    // Reloading on k* = 1.5e5: 1.5e5 (5e-6 - 1e-5/3) = 0.25 (k1 delta = 0.5): on the branch.
    {5e-6, 0.25, 1e-5, 1.5e5},
    // 1.5e5 (3e-5 - 1e-5/3) = 4 >= k1 delta = 3: back on the virgin line at dm = 1e-5, not at
    // the 2e-5 of the first cycle (the adhesive limit moved it): f = 3, dm = 3e-5,
    // k* = 1e5 + 5e9 * 3e-5 = 2.5e5, delta_0 = 0.6 * 3e-5 = 1.8e-5.
    {3e-5, 3.0, 3e-5, 2.5e5},
    // 2.5e5 (2.4e-5 - 1.8e-5) = 1.5 (k1 delta = 2.4, -kc delta = -1.2): unloading branch.
    {2.4e-5, 1.5, 3e-5, 2.5e5},
    // Beyond delta_p: 2.5e5 (1e-4 - 1.8e-5) = 20.5 >= 10: virgin, f = 10, dm = 1e-4 >= delta_p,
    // so k* = k2 = 5e5 and delta_0 = 0.8e-4.
    {1e-4, 10.0, 1e-4, 5e5},
    // Unloading on k2: 5e5 (9e-5 - 8e-5) = 5.
    {9e-5, 5.0, 1e-4, 5e5},
    {8e-5, 0.0, 1e-4, 5e5},
    // 5e5 (7e-5 - 8e-5) = -5 <= -kc delta = -3.5: adhesive, f = -3.5. The root below delta_p,
    // (3.5e5 + sqrt(1.225e11 + 2.1e11))/1e10 = 9.27e-5, is not below delta_p, so the k2 branch:
    // dm = 5.5e5 * 7e-5 / 4e5 = 9.625e-5 (>= delta_p: k* = k2), delta_0 = 0.8 dm = 7.7e-5.
    {7e-5, -3.5, 9.625e-5, 5e5},
    // Reloading on k2 from delta_0 = 7.7e-5: 5e5 (8.7e-5 - 7.7e-5) = 5 (k1 delta = 8.7).
    {8.7e-5, 5.0, 9.625e-5, 5e5},
    {7.7e-5, 0.0, 9.625e-5, 5e5},
};

LudingNormal cycle_law(double gamma_n) { return {1e5, 5e5, 5e4, 0.064, gamma_n}; }

void expect_rel(double actual, double expected, double scale, const char* what, int step) {
  EXPECT_NEAR(actual, expected, kRel * scale) << what << " at step " << step;
}

TEST(LudingCycles, PlasticLimitAndBranchStiffness) {
  const LudingNormal law = cycle_law(0.0);
  expect_rel(law.plastic_limit(kA), 8e-5, 8e-5, "delta_p", -1);
  expect_rel(law.unloading_stiffness(2e-5, 8e-5), 2e5, 2e5, "k*", -1);
  expect_rel(law.unloading_stiffness(9e-5, 8e-5), 5e5, 5e5, "k*", -1);
}

TEST(LudingCycles, ForcesAndMaximumOverlapOverTheCycles) {
  const LudingNormal law = cycle_law(0.0);
  double history[1] = {0.0};
  int i = 0;
  for (const Step& s : kCycle) {
    const NormalResult r = law.force(s.delta, 0.0, kA, history);
    // Scale: the larger of the force and 1 N, so that forces zero by hand need |f| < 1e-12 N.
    expect_rel(r.force, s.force, std::fmax(std::fabs(s.force), kForce), "force", i);
    expect_rel(history[0], s.delta_max, s.delta_max, "delta_max", i);
    expect_rel(r.stiffness, s.k_star, s.k_star, "stiffness", i);
    // Elastic energy on the branch: 1/2 k* (delta - delta_0)^2, and for the virgin line
    // (delta = dm) the same with delta_0 = (1 - k1/k*) dm.
    const double delta_0 = (1.0 - 1e5 / s.k_star) * s.delta_max;
    const double stretch = s.delta - delta_0;
    const double energy = 0.5 * s.k_star * stretch * stretch;
    EXPECT_NEAR(r.energy, energy, 1e-12 * std::fmax(energy, 1e-5)) << "energy at step " << i;
    // Friction's normal force is the repulsive part f + kc delta, never negative.
    const double coulomb = std::fmax(0.0, s.force + 5e4 * s.delta);
    EXPECT_NEAR(r.coulomb, coulomb, kRel * std::fmax(coulomb, kForce)) << "coulomb at step " << i;
    ++i;
  }
}

TEST(LudingCycles, OnTheAdhesiveLimitTheCoulombForceIsZero) {
  // kCycle[12] (f = -kc delta at 7e-5): f + kc delta = 0 exactly by hand.
  const LudingNormal law = cycle_law(0.0);
  double history[1] = {0.0};
  NormalResult r{};
  for (int i = 0; i <= 12; ++i) r = law.force(kCycle[i].delta, 0.0, kA, history);
  EXPECT_NEAR(r.force, -3.5, kRel * 3.5);
  EXPECT_NEAR(r.coulomb, 0.0, kRel * 3.5);
}

TEST(LudingCycles, TheDashpotAddsToEveryBranchWithoutChangingTheHistory) {
  // gamma_n = 0.1 kg/s at d(delta)/dt = 1e-3 m/s adds 1e-4 N, the hysteresis is unchanged.
  const LudingNormal damped = cycle_law(0.1);
  const LudingNormal plain = cycle_law(0.0);
  double h_damped[1] = {0.0}, h_plain[1] = {0.0};
  int i = 0;
  for (const Step& s : kCycle) {
    const NormalResult d = damped.force(s.delta, 1e-3, kA, h_damped);
    const NormalResult p = plain.force(s.delta, 1e-3, kA, h_plain);
    expect_rel(d.force, s.force + 1e-4, std::fmax(std::fabs(s.force), kForce), "damped", i);
    EXPECT_EQ(h_damped[0], h_plain[0]) << "history at step " << i;
    EXPECT_EQ(d.coulomb, p.coulomb) << "coulomb at step " << i;  // elastic part only
    ++i;
  }
}

}  // namespace
}  // namespace granwave
