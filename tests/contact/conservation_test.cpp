// Every named law conserves linear momentum and angular momentum about the contact point.
#include <gtest/gtest.h>

#include <random>

#include "granwave/contact/laws.hpp"
#include "granwave/core/vec3.hpp"
#include "two_body.hpp"

namespace granwave {
namespace {

const LinearNormal kLinear{1e5, 0.05};
const HertzNormal kHertz{4.5e7, 0.05};
const LudingNormal kLuding{5e4, 2e5, 1e4, 0.05, 0.05};
const CoulombSpring kSpring{2e4, 0.02, 0.5, 0.4};

std::vector<AnyContactLaw> all_laws() {
  return {LinearFrictionless{kLinear, {}}, LinearFrictional{kLinear, kSpring},
          HertzFrictionless{kHertz, {}},   HertzFrictional{kHertz, kSpring},
          LudingFrictionless{kLuding, {}}, LudingFrictional{kLuding, kSpring}};
}

TEST(ContactLaws, ConserveMomentumAndAngularMomentum) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const AnyContactLaw& any : all_laws()) {
    std::visit(
        [&](const auto& law) {
          using Law = std::decay_t<decltype(law)>;
          std::vector<double> history(Law::history_size, 0.0);
          for (int trial = 0; trial < 50; ++trial) {
            test::Body lo = test::sphere(1e-3 * (1 + 0.1 * u(rng)), 2000);
            test::Body hi = test::sphere(1e-3 * (1 + 0.1 * u(rng)), 2000);
            const Vec3 dir = [&] {
              Vec3 d{u(rng), u(rng), u(rng)};
              return (1.0 / norm(d)) * d;
            }();
            const double dist = (lo.radius + hi.radius) * (1.0 - 1e-3 * (1 + u(rng)) / 2);
            for (int d = 0; d < 3; ++d) {
              lo.r[d] = dist * dir[d];
              lo.v[d] = 0.01 * u(rng);
              hi.v[d] = 0.01 * u(rng);
              lo.w[d] = 10 * u(rng);
              hi.w[d] = 10 * u(rng);
            }
            // Several steps so the tangential spring and plastic history build up.
            PairOutput c;
            for (int s = 0; s < 5; ++s)
              c = evaluate_pair(law, test::pair_input(lo, hi), history.data(), 1e-7);
            ASSERT_TRUE(c.touching);
            double t_lo[3], t_hi[3];
            contact_torque(c, c.lever_self, t_lo);
            contact_torque(c, c.lever_other, t_hi);
            // About the contact point x_c = r_lo - a'_lo n = r_hi + a'_hi n:
            const Vec3 n{c.normal[0], c.normal[1], c.normal[2]};
            const Vec3 f{c.force[0], c.force[1], c.force[2]};
            const Vec3 arm_lo = c.lever_self * n, arm_hi = -c.lever_other * n;
            const Vec3 total = cross(arm_lo, f) + cross(arm_hi, -f) +
                               Vec3{t_lo[0], t_lo[1], t_lo[2]} + Vec3{t_hi[0], t_hi[1], t_hi[2]};
            const double scale = norm(f) * lo.radius + 1e-300;
            EXPECT_LT(norm(total), 1e-12 * scale) << "law index " << any.index();
          }
        },
        any);
  }
}

TEST(ContactLaws, BothOrientationsSeeTheSamePair) {
  // Linear momentum: the force on hi is by construction -force on lo; what must hold is
  // that a law's force depends only on the configuration, so evaluate with the roles'
  // data swapped and the normal flipped and expect the exact negative.
  const LinearFrictional law{kLinear, kSpring};
  test::Body a = test::sphere(1e-3, 2000), b = test::sphere(1e-3, 2000);
  a.r[0] = 1.9995e-3;
  a.v[1] = 0.01;
  b.w[2] = 3.0;
  std::vector<double> h1(LinearFrictional::history_size, 0.0), h2 = h1;
  const PairOutput ab = evaluate_pair(law, test::pair_input(a, b), h1.data(), 1e-7);
  const PairOutput ba = evaluate_pair(law, test::pair_input(b, a), h2.data(), 1e-7);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(ab.force[d], -ba.force[d], 1e-15);
}

}  // namespace
}  // namespace granwave
