// The FCC bar: geometry, ids, fixed layers, polydispersity.
#include "granwave/packing/fcc_bar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "granwave/neighbor/neighbor_list.hpp"

namespace granwave {
namespace {

TEST(FccBar, TwelveEqualOverlapsPerParticle) {
  FccBarSpec spec;
  spec.layers = 10;
  spec.periodic = {true, true, true};
  spec.fixed_layers = {};
  const Packing bar = build_fcc_bar(spec);
  const ParticleStore& p = bar.particles;
  ASSERT_EQ(p.size(), 160u);
  ContactList c;
  build_brute_force(p, bar.box, 1e-5, c);
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(c.end(i) - c.begin(i), 12u) << "particle " << i;
    for (std::size_t k = c.begin(i); k < c.end(i); ++k) {
      const std::size_t j = c.partner[k];
      Vec3 d = p.position(i) - p.position(j);
      d += c.shift(k);
      EXPECT_NEAR(2e-3 - norm(d), 1e-6, 1e-15);
    }
  }
  EXPECT_NEAR(bar.layer_spacing, (2e-3 - 1e-6) / std::sqrt(2.0), 1e-18);
  EXPECT_NEAR(bar.box.length(0), 4 * (2e-3 - 1e-6), 1e-18);
}

TEST(FccBar, IdsLayersAndFixedEnds) {
  FccBarSpec spec;
  spec.layers = 6;
  const Packing bar = build_fcc_bar(spec);
  const ParticleStore& p = bar.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.id[i], static_cast<GlobalId>(i));
    EXPECT_EQ(p.layer[i], static_cast<int>(i / 16));
    const bool end = p.layer[i] == 0 || p.layer[i] == 5;
    EXPECT_EQ(p.fixed[i] != 0, end);
    EXPECT_EQ(p.inv_mass[i] == 0.0, end);
  }
}

TEST(FccBar, PolydisperseRadiiAreSeededAndBounded) {
  FccBarSpec spec;
  spec.layers = 20;
  spec.radius_half_width = 2e-6;
  spec.seed = 42;
  const Packing a = build_fcc_bar(spec), b = build_fcc_bar(spec);
  spec.seed = 43;
  const Packing c = build_fcc_bar(spec);
  double lo = 1, hi = 0;
  bool differs = false;
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    EXPECT_EQ(a.particles.radius[i], b.particles.radius[i]);
    differs = differs || a.particles.radius[i] != c.particles.radius[i];
    lo = std::min(lo, a.particles.radius[i]);
    hi = std::max(hi, a.particles.radius[i]);
  }
  EXPECT_TRUE(differs);
  EXPECT_GE(lo, 1e-3 - 2e-6);
  EXPECT_LE(hi, 1e-3 + 2e-6);
  EXPECT_GT(hi - lo, 3e-6);
}

// What each rank builds of a split bar must be, column by column, bit by bit, the whole
// bar's particles of those layers: polydisperse radii included, in both orientations.
TEST(FccBar, LayerRangesRebuildTheWholeBarBitwise) {
  for (const CrystalAxis axis : {CrystalAxis::z, CrystalAxis::x}) {
    FccBarSpec spec;
    spec.axis = axis;
    spec.nx = 3;
    spec.ny = 2;
    spec.layers = 23;
    spec.radius_half_width = 2e-6;
    spec.seed = 7;
    spec.fixed_layers = {0, 5, -1};
    const Packing whole = build_fcc_bar(spec);
    const ParticleStore& w = whole.particles;
    for (const std::vector<int>& cuts :
         {std::vector<int>{0, 23}, std::vector<int>{0, 1, 23}, std::vector<int>{0, 8, 9, 17, 23}}) {
      std::size_t next = 0;
      for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
        const Packing part = build_fcc_bar_layers(spec, cuts[c], cuts[c + 1]);
        EXPECT_EQ(part.layer_z, whole.layer_z);
        EXPECT_EQ(part.box.hi[2], whole.box.hi[2]);
        const ParticleStore& p = part.particles;
        ASSERT_EQ(p.size(), std::size_t(6 * (cuts[c + 1] - cuts[c])));
        for (std::size_t i = 0; i < p.size(); ++i, ++next) {
          ASSERT_EQ(p.id[i], w.id[next]);
          EXPECT_EQ(p.layer[i], w.layer[next]);
          EXPECT_EQ(p.fixed[i], w.fixed[next]);
          EXPECT_EQ(p.radius[i], w.radius[next]);
          EXPECT_EQ(p.mass[i], w.mass[next]);
          for (int d = 0; d < 3; ++d) EXPECT_EQ(p.r[d][i], w.r[d][next]);
        }
      }
      EXPECT_EQ(next, w.size());
    }
  }
  FccBarSpec spec;
  EXPECT_THROW(build_fcc_bar_layers(spec, 5, 201), std::invalid_argument);
  EXPECT_THROW(build_fcc_bar_layers(spec, 6, 5), std::invalid_argument);
  EXPECT_EQ(build_fcc_bar_layers(spec, 4, 4).particles.size(), 0u);
}

TEST(FccBar, RejectsOddLayersWithPeriodicZ) {
  FccBarSpec spec;
  spec.layers = 7;
  spec.periodic = {true, true, true};
  EXPECT_THROW(build_fcc_bar(spec), std::invalid_argument);
  spec.periodic = {true, true, false};
  spec.fixed_layers = {7};
  EXPECT_THROW(build_fcc_bar(spec), std::invalid_argument);
}

}  // namespace
}  // namespace granwave
