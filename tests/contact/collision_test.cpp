// Contact duration and restitution of the linear spring-dashpot (validation.md).
#include <gtest/gtest.h>

#include <cstdio>

#include "granwave/contact/laws.hpp"
#include "two_body.hpp"

namespace granwave {
namespace {

struct CollisionResult {
  double duration = 0.0;
  double restitution = 0.0;
};

// Head-on collision along z of two equal spheres (a = 1 mm, rho = 2000), each
// approaching at 0.01 m/s; contact start and end interpolated between steps.
CollisionResult collide(const LinearFrictionless& law, double dt) {
  test::Body lo = test::sphere(1e-3, 2000.0), hi = test::sphere(1e-3, 2000.0);
  lo.r[2] = 2e-3 + 1e-7;  // just apart
  lo.v[2] = -0.01;
  hi.v[2] = 0.01;
  const double approach = lo.v[2] - hi.v[2];
  double gap_prev = (lo.r[2] - hi.r[2]) - 2e-3, t = 0.0, start = -1.0;
  PairOutput c = evaluate_pair(law, test::pair_input(lo, hi), nullptr, dt);
  for (int step = 0; step < 10000000; ++step) {
    test::kick(lo, hi, c, 0.5 * dt);
    test::drift(lo, dt);
    test::drift(hi, dt);
    c = evaluate_pair(law, test::pair_input(lo, hi), nullptr, dt);
    test::kick(lo, hi, c, 0.5 * dt);
    t += dt;
    const double gap = (lo.r[2] - hi.r[2]) - 2e-3;
    if (start < 0.0 && gap < 0.0) start = t - dt * gap / (gap - gap_prev);
    if (start >= 0.0 && gap >= 0.0) {
      const double end = t - dt * gap / (gap - gap_prev);
      return {end - start, -(lo.v[2] - hi.v[2]) / approach};
    }
    gap_prev = gap;
  }
  return {};
}

TEST(LinearCollision, ElasticDurationMatchesValidation) {
  const CollisionResult r = collide(LinearFrictionless{{1e5, 0.0}, {}}, 2e-9);
  std::printf("elastic: t_c = %.6e s, r = %.6f\n", r.duration, r.restitution);
  EXPECT_NEAR(r.duration, 2.03327e-5, 2.03327e-5 * 0.002);
  EXPECT_NEAR(r.restitution, 1.0, 1e-4);
}

TEST(LinearCollision, DampedDurationAndRestitutionMatchValidation) {
  const CollisionResult r = collide(LinearFrictionless{{1e5, 0.1}, {}}, 2e-9);
  std::printf("gamma_n = 0.1: t_c = %.6e s, r = %.6f\n", r.duration, r.restitution);
  EXPECT_NEAR(r.duration, 2.03936e-5, 2.03936e-5 * 0.002);
  EXPECT_NEAR(r.restitution, 0.7839, 0.7839 * 0.005);
}

}  // namespace
}  // namespace granwave
