// Coulomb friction: stick, then slip exactly at mu_s f_n; the spring follows the contact
// frame when the pair turns (objectivity).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "granwave/contact/laws.hpp"
#include "granwave/core/vec3.hpp"
#include "two_body.hpp"

namespace granwave {
namespace {

// Drives lo tangentially at constant velocity with the overlap held fixed and returns
// the tangential force magnitude and sliding flag of each step.
struct Trace {
  std::vector<double> force;
  std::vector<double> sliding;
};

Trace drive(const LinearFrictional& law, int steps, double speed, double dt) {
  test::Body lo = test::sphere(1e-3, 2000), hi = test::sphere(1e-3, 2000);
  lo.r[2] = 2e-3 - 1e-6;
  lo.v[0] = speed;
  std::vector<double> h(LinearFrictional::history_size, 0.0);
  Trace trace;
  for (int s = 0; s < steps; ++s) {
    const PairOutput c = evaluate_pair(law, test::pair_input(lo, hi), h.data(), dt);
    EXPECT_LE(c.tangential[0], 0.0);  // opposes the motion of lo
    trace.force.push_back(std::hypot(c.tangential[0], c.tangential[1], c.tangential[2]));
    trace.sliding.push_back(h[3]);
  }
  return trace;
}

TEST(CoulombSpring, SticksThenSlipsAtStaticLimit) {
  const double kn = 1e5, kt = 2e4, mu_s = 0.5, mu_d = 0.3, dt = 1e-7, speed = 0.1;
  const double fn = kn * 1e-6, increment = kt * speed * dt;
  const Trace trace = drive(LinearFrictional{{kn, 0.0}, {kt, 0.0, mu_s, mu_d}}, 600, speed, dt);
  // The elastic force grows by k_t v dt per step while it stays within mu_s f_n ...
  const int first_slip = static_cast<int>(std::floor(mu_s * fn / increment + 1e-9));
  for (int s = 0; s < first_slip; ++s) {
    EXPECT_NEAR(trace.force[s], increment * (s + 1), 1e-12 * fn) << "step " << s;
    EXPECT_EQ(trace.sliding[s], 0.0) << "step " << s;
  }
  EXPECT_LE(trace.force[first_slip - 1], mu_s * fn);
  // ... and the first test force beyond it slides at mu_d f_n, and keeps sliding while
  // the drive goes on.
  EXPECT_GT(increment * (first_slip + 1), mu_s * fn);
  for (std::size_t s = first_slip; s < trace.force.size(); ++s) {
    EXPECT_NEAR(trace.force[s], mu_d * fn, 1e-12 * fn) << "step " << s;
    EXPECT_EQ(trace.sliding[s], 1.0) << "step " << s;
  }
}

TEST(CoulombSpring, EqualCoefficientsSlideAtTheLimit) {
  const double kn = 1e5, fn = kn * 1e-6, mu = 0.4;
  const Trace trace = drive(LinearFrictional{{kn, 0.0}, {2e4, 0.0, mu, mu}}, 600, 0.1, 1e-7);
  for (int s = 300; s < 600; ++s) EXPECT_NEAR(trace.force[s], mu * fn, 1e-12 * fn);
}

TEST(CoulombSpring, SticksAgainWhenTheDriveStops) {
  const LinearFrictional law{{1e5, 0.0}, {2e4, 0.0, 0.5, 0.3}};
  test::Body lo = test::sphere(1e-3, 2000), hi = test::sphere(1e-3, 2000);
  lo.r[2] = 2e-3 - 1e-6;
  lo.v[0] = 0.1;
  std::vector<double> h(LinearFrictional::history_size, 0.0);
  for (int s = 0; s < 400; ++s) evaluate_pair(law, test::pair_input(lo, hi), h.data(), 1e-7);
  ASSERT_EQ(h[3], 1.0);
  // A small step back unloads the spring below mu_d f_n: the contact sticks again.
  lo.v[0] = -0.01;
  const PairOutput c = evaluate_pair(law, test::pair_input(lo, hi), h.data(), 1e-7);
  EXPECT_EQ(h[3], 0.0);
  EXPECT_NEAR(std::abs(c.tangential[0]), 0.3 * 1e5 * 1e-6 - 2e4 * 0.01 * 1e-7, 1e-13);
}

TEST(CoulombSpring, SpringTurnsWithTheContactFrame) {
  // Build a stuck spring, then rotate the touching pair rigidly about y by 90 degrees in
  // small steps (velocities and spins of a rigid rotation give zero sliding velocity).
  const double kt = 2e4, dt = 1e-7;
  const LinearFrictional law{{1e5, 0.0}, {kt, 0.0, 10.0, 10.0}};
  test::Body lo = test::sphere(1e-3, 2000), hi = test::sphere(1e-3, 2000);
  const double dist = 2e-3 - 1e-6;
  lo.r[2] = dist;
  lo.v[0] = 0.01;
  std::vector<double> h(LinearFrictional::history_size, 0.0);
  for (int s = 0; s < 20; ++s) evaluate_pair(law, test::pair_input(lo, hi), h.data(), dt);
  const PairOutput before = evaluate_pair(law, test::pair_input(lo, hi), h.data(), 0.0);
  const double magnitude =
      std::hypot(before.tangential[0], before.tangential[1], before.tangential[2]);
  ASSERT_GT(magnitude, 0.0);

  const int turns = 2000;
  const double omega = (M_PI / 2) / (turns * dt);
  for (int s = 1; s <= turns; ++s) {
    const double angle = omega * dt * s;
    lo.r[0] = dist * std::sin(angle);
    lo.r[2] = dist * std::cos(angle);
    // Rigid rotation about y through hi: v = omega x r, spins omega.
    lo.v[0] = omega * lo.r[2];
    lo.v[2] = -omega * lo.r[0];
    lo.w[1] = hi.w[1] = omega;
    evaluate_pair(law, test::pair_input(lo, hi), h.data(), dt);
  }
  const PairOutput after = evaluate_pair(law, test::pair_input(lo, hi), h.data(), 0.0);
  const Vec3 ft{after.tangential[0], after.tangential[1], after.tangential[2]};
  const Vec3 n{after.normal[0], after.normal[1], after.normal[2]};
  EXPECT_NEAR(norm(ft), magnitude, 1e-9 * magnitude);
  EXPECT_LT(std::abs(dot(ft, n)), 1e-9 * magnitude);
  // Initially f_t was along -x with n along +z; after a quarter turn about y the frame
  // maps x -> -z, so f_t points along +z.
  EXPECT_NEAR(ft.z / magnitude, 1.0, 1e-3);
}

}  // namespace
}  // namespace granwave
