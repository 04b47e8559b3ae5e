// The FCC bar turned along the crystal's x axis (packing.orientation = "x"): the same
// crystal as the reference bar, turned by (x, y, z) -> (y, z, x).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "granwave/neighbor/neighbor_list.hpp"
#include "granwave/packing/fcc_bar.hpp"

namespace granwave {
namespace {

constexpr double kS = 2e-3 - 1e-6;  // contact distance 2a - delta

FccBarSpec periodic_spec(CrystalAxis axis) {
  FccBarSpec spec;
  spec.axis = axis;
  spec.layers = 12;
  spec.periodic = {true, true, true};
  spec.fixed_layers = {};
  return spec;
}

// Branch vectors r_i - r_j of particle i's contacts, rounded to 1e-9 m and sorted.
std::vector<std::array<long, 3>> bonds_of(const Packing& bar, const ContactList& c, std::size_t i,
                                          bool turn) {
  std::vector<std::array<long, 3>> out;
  for (std::size_t k = c.begin(i); k < c.end(i); ++k) {
    Vec3 d = bar.particles.position(i) - bar.particles.position(c.partner[k]);
    d += c.shift(k);
    if (turn) d = Vec3{d.y, d.z, d.x};
    out.push_back({std::lround(d.x * 1e9), std::lround(d.y * 1e9), std::lround(d.z * 1e9)});
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FccBarAlongX, GeometryOfTheCrystalPlanesNormalToX) {
  const Packing bar = build_fcc_bar(periodic_spec(CrystalAxis::x));
  EXPECT_EQ(bar.particles.size(), 16u * 12u);
  EXPECT_NEAR(bar.layer_spacing, 0.5 * kS, 1e-18);
  EXPECT_NEAR(bar.box.length(0), 4 * kS, 1e-17);
  EXPECT_NEAR(bar.box.length(1), 4 * std::sqrt(2.0) * kS, 1e-17);
  EXPECT_NEAR(bar.box.length(2), 12 * 0.5 * kS, 1e-17);
  for (std::size_t i = 0; i < bar.particles.size(); ++i)
    EXPECT_NEAR(bar.particles.r[2][i], bar.layer_z[bar.particles.layer[i]], 1e-18);
}

TEST(FccBarAlongX, TwelveEqualOverlapsAndTheReferenceBondsTurned) {
  const Packing along_x = build_fcc_bar(periodic_spec(CrystalAxis::x));
  const Packing along_z = build_fcc_bar(periodic_spec(CrystalAxis::z));
  ContactList cx, cz;
  build_brute_force(along_x.particles, along_x.box, 1e-5, cx);
  build_brute_force(along_z.particles, along_z.box, 1e-5, cz);
  // The reference crystal's 12 branch vectors, turned into the bar's frame.
  const auto reference = bonds_of(along_z, cz, 0, true);
  ASSERT_EQ(reference.size(), 12u);
  const ParticleStore& p = along_x.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(cx.end(i) - cx.begin(i), 12u) << "particle " << i;
    std::array<int, 5> per_layer_step{};  // contacts in layers l-2 .. l+2
    for (std::size_t k = cx.begin(i); k < cx.end(i); ++k) {
      const std::size_t j = cx.partner[k];
      Vec3 d = p.position(i) - p.position(j);
      d += cx.shift(k);
      EXPECT_NEAR(2e-3 - norm(d), 1e-6, 1e-15);
      const int step = static_cast<int>(std::lround(-d.z / along_x.layer_spacing));
      ASSERT_LE(std::abs(step), 2);
      ++per_layer_step[step + 2];
    }
    EXPECT_EQ(per_layer_step, (std::array<int, 5>{1, 4, 2, 4, 1})) << "particle " << i;
    EXPECT_EQ(bonds_of(along_x, cx, i, false), reference) << "particle " << i;
  }
}

TEST(FccBarAlongX, IdsLayersFixedEndsAndRadiiAsTheReference) {
  FccBarSpec spec;
  spec.axis = CrystalAxis::x;
  spec.layers = 7;
  spec.fixed_layers = {0, 1, -2, -1};
  spec.radius_half_width = 2e-6;
  const Packing bar = build_fcc_bar(spec);
  spec.axis = CrystalAxis::z;
  const Packing reference = build_fcc_bar(spec);
  const ParticleStore& p = bar.particles;
  ASSERT_EQ(p.size(), reference.particles.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.id[i], static_cast<GlobalId>(i));
    EXPECT_EQ(p.layer[i], static_cast<int>(i / 16));
    const bool end = p.layer[i] <= 1 || p.layer[i] >= 5;
    EXPECT_EQ(p.fixed[i] != 0, end);
    EXPECT_EQ(p.radius[i], reference.particles.radius[i]);  // the same draws, in id order
  }
  EXPECT_FALSE(bar.box.periodic[2]);
}

}  // namespace
}  // namespace granwave
