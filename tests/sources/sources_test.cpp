// Excitation: which particles a source touches and how.
#include "granwave/sources/sources.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "granwave/packing/fcc_bar.hpp"

namespace granwave {
namespace {

Packing bar(bool periodic_z) {
  FccBarSpec spec;
  spec.layers = 20;
  spec.periodic = {true, true, periodic_z};
  spec.fixed_layers = periodic_z ? std::vector<int>{} : std::vector<int>{0, -1};
  return build_fcc_bar(spec);
}

TEST(Sources, VelocityPulseSetsOneLayersMobileParticles) {
  Packing b = bar(false);
  ParticleStore& p = b.particles;
  EXPECT_EQ(apply_velocity_pulse(p, 1, {0, 0, 0.01}, {0, 0, 2.0}), 16u);
  EXPECT_EQ(apply_velocity_pulse(p, 0, {0, 0, 0.01}, {0, 0, 0}), 0u);  // fixed layer
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.v[2][i], p.layer[i] == 1 ? 0.01 : 0.0);
    EXPECT_EQ(p.w[2][i], p.layer[i] == 1 ? 2.0 : 0.0);
  }
}

TEST(Sources, LayerShiftMovesTheWholeLayer) {
  Packing b = bar(false);
  ParticleStore& p = b.particles;
  const ParticleStore before = p;
  EXPECT_EQ(apply_layer_shift(p, 0, {0, 0, 2e-7}), 16u);
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_EQ(p.r[2][i] - before.r[2][i],
              p.layer[i] == 0 ? (before.r[2][i] + 2e-7) - before.r[2][i] : 0.0);
}

TEST(Sources, StandingWaveFollowsTheModes) {
  Packing b = bar(true);
  ParticleStore& p = b.particles;
  const double length = b.box.length(2);
  apply_standing_wave(p, b.layer_z, b.box.lo.z, length, {2, 3}, 0.01);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double z = b.layer_z[p.layer[i]];
    const double expected = 0.01 * (std::sin(2 * std::numbers::pi * 2 * z / length) +
                                    std::sin(2 * std::numbers::pi * 3 * z / length));
    EXPECT_NEAR(p.v[2][i], expected, 1e-15);
    EXPECT_EQ(p.v[0][i], 0.0);
  }
}

}  // namespace
}  // namespace granwave
