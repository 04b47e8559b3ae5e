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

// |sum_l x_l e^{-2 pi i q l / L}| * 2 / L (1 / L for q = L/2): the amplitude of mode q in a
// profile over the L layers.
double mode_amplitude(const std::vector<double>& x, int q) {
  const int layers = static_cast<int>(x.size());
  double re = 0.0, im = 0.0;
  for (int l = 0; l < layers; ++l) {
    re += x[l] * std::cos(2 * std::numbers::pi * q * l / layers);
    im -= x[l] * std::sin(2 * std::numbers::pi * q * l / layers);
  }
  return std::hypot(re, im) * (2 * q == layers ? 1.0 : 2.0) / layers;
}

std::vector<double> layer_profile(const Packing& b) {
  std::vector<double> v(b.n_layers, 0.0);
  const ParticleStore& p = b.particles;
  for (std::size_t i = 0; i < p.size(); ++i) v[p.layer[i]] = p.v[2][i];
  return v;
}

TEST(Sources, StandingWaveIsAPureModeOfItsAmplitude) {
  for (int kappa : {1, 3, 4, 7, 10}) {
    Packing b = bar(true);  // 20 layers: modes 1 .. 10
    apply_standing_wave(b.particles, b.layer_z, b.box.lo.z, b.box.length(2), {kappa}, 0.02);
    const std::vector<double> v = layer_profile(b);
    for (int q = 0; q <= 10; ++q)
      EXPECT_NEAR(mode_amplitude(v, q), q == kappa ? 0.02 : 0.0, 1e-16) << kappa << " " << q;
  }
}

TEST(Sources, ShortestStandingWaveHasItsExtremaOnTheLayerCentres) {
  Packing b = bar(true);
  apply_standing_wave(b.particles, b.layer_z, b.box.lo.z, b.box.length(2), {10}, 0.01);
  const ParticleStore& p = b.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_NEAR(p.v[2][i], p.layer[i] % 2 == 0 ? 0.01 : -0.01, 1e-17);
}

TEST(Sources, StandingWaveFollowsTheLayerMeanNotTheParticle) {
  Packing b = bar(true);
  ParticleStore& p = b.particles;
  // A particle out of line with its layer still moves with the layer...
  p.r[2][5] += 0.3 * b.layer_spacing;
  // ... and a layer whose mean z moved carries its whole layer along.
  std::vector<double> layer_z = b.layer_z;
  layer_z[3] += 0.25 * b.layer_spacing;
  p.fixed[17] = 1;  // fixed particles keep their velocity
  p.v[2][17] = 0.5;
  const double length = b.box.length(2);
  apply_standing_wave(p, layer_z, b.box.lo.z, length, {2}, 0.01);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i == 17) {
      EXPECT_EQ(p.v[2][i], 0.5);
      continue;
    }
    EXPECT_EQ(p.v[2][i], 0.01 * std::sin(2 * std::numbers::pi * 2 * layer_z[p.layer[i]] / length));
  }
}

}  // namespace
}  // namespace granwave
