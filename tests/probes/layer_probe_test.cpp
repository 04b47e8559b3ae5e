// Layer signals of a hand-computed two-particle packing.
#include "granwave/probes/layer_probe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "granwave/integrate/force_pass.hpp"
#include "granwave/neighbor/neighbor_list.hpp"

namespace granwave {
namespace {

TEST(LayerProbe, TwoParticlesByHand) {
  const double a = 1e-3, delta = 1e-6, kn = 1e5, rho = 2000;
  ParticleStore p;
  ParticleSpec lower;
  lower.id = 0;
  lower.layer = 0;
  lower.radius = a;
  lower.density = rho;
  lower.position = {5e-3, 5e-3, 0.0};
  ParticleSpec upper = lower;
  upper.id = 1;
  upper.layer = 1;
  upper.position.z = 2 * a - delta;
  p.add_local(lower);
  p.add_local(upper);
  p.set_reference_state();
  // Move and spin after the reference was taken.
  p.r[0][0] += 2e-7;
  p.v[2][0] = 0.01;
  p.w[1][1] = 3.0;

  Box box{{0, 0, -0.01}, {0.01, 0.01, 0.01}, {true, true, false}};
  ContactList contacts;
  NeighborList(1e-4).build(p, box, contacts);
  ContactRecord record;
  compute_forces(LinearFrictionless{{kn, 0.0}, {}}, {}, 1e-7, p, contacts, &record);

  const double layer_volume = 0.01 * 0.01 * 1e-3;
  SerialCommunicator comm;
  const Sample s = LayerProbe(2, layer_volume).sample(p, record, 6, comm);
  const double m = rho * 4.0 / 3.0 * std::numbers::pi * a * a * a;
  const double inertia = 0.4 * m * a * a;
  // Particle 0 moved by 2e-7 in x (before the force pass, which it does not change).
  const double overlap = 2 * a - std::hypot(2e-7, 2 * a - delta);
  const double force = kn * overlap, lever = a - overlap / 2;
  const double cos_z = (2 * a - delta) / std::hypot(2e-7, 2 * a - delta);
  const double sin_x = 2e-7 / std::hypot(2e-7, 2 * a - delta);

  EXPECT_NEAR(s.layer(kUx, 0), 2e-7, 1e-18);  // (5e-3 + 2e-7) - 5e-3 rounds
  EXPECT_DOUBLE_EQ(s.layer(kUx, 1), 0.0);
  EXPECT_DOUBLE_EQ(s.layer(kVx + 2, 0), 0.01);
  EXPECT_DOUBLE_EQ(s.layer(kWx + 1, 1), 3.0);
  EXPECT_NEAR(s.layer(kEkin, 0), 0.5 * m * 1e-4, 1e-24);
  EXPECT_NEAR(s.layer(kEkin, 1), 0.5 * inertia * 9.0, 1e-24);
  EXPECT_NEAR(s.layer(kEpot, 0), 0.25 * kn * overlap * overlap, 1e-24);
  EXPECT_NEAR(s.layer(kEpot, 1), 0.25 * kn * overlap * overlap, 1e-24);
  // sigma = (1/V) (x_c - r_i) (x) f_i, compression negative. For the lower particle
  // n = (sin, 0, -cos) points to it, x_c - r = -a' n and f = F n, so
  // zz = -a' F cos^2 / V and xz = -a' n_x f_z / V = +a' F sin cos / V; the upper
  // particle has both vectors reversed, so the same values.
  const double zz = -lever * force * cos_z * cos_z / layer_volume;
  const double xz = lever * force * sin_x * cos_z / layer_volume;
  for (int l = 0; l < 2; ++l) {
    EXPECT_NEAR(s.layer(kSigmaXX + 2, l), zz, 1e-9 * std::abs(zz));
    EXPECT_NEAR(s.layer(kSigmaXX + 3, l), xz, 1e-6 * std::abs(xz));
    EXPECT_NEAR(s.layer(kSigmaXX + 1, l), 0.0, 1e-12 * std::abs(zz));  // yy
  }
  EXPECT_NEAR(s.global(kGlobalEkin), 0.5 * m * 1e-4 + 0.5 * inertia * 9.0, 1e-22);
  EXPECT_NEAR(s.global(kGlobalEpot), 0.5 * kn * overlap * overlap, 1e-22);
  EXPECT_EQ(s.global(kCoordination), 1.0);
  EXPECT_EQ(s.global(kContacts), 1.0);
  EXPECT_EQ(s.global(kClapping), 3.0);  // 6 entry changes = 3 contact changes
}

TEST(LayerProbe, FieldNamesFollowTheInterface) {
  ASSERT_EQ(layer_field_names().size(), 17u);
  EXPECT_EQ(layer_field_names()[kVx + 2], "v_z");
  EXPECT_EQ(layer_field_names()[kEkin], "ekin");
  EXPECT_EQ(layer_field_names()[kSigmaXX + 3], "sigma_xz");
  EXPECT_EQ(global_field_names()[kClapping], "clapping");
}

}  // namespace
}  // namespace granwave
