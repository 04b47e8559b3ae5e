// Micro-macro stiffness tensor on a lattice with a known answer: simple cubic, spacing d.
#include "granwave/analysis/stiffness_tensor.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace granwave {
namespace {

// One particle per cell d^3 with its three contacts along x, y, z (each counted once).
struct SimpleCubic {
  double d = 2e-3, kn = 1e5, kt = 2e4;
  std::vector<double> branch{d, 0, 0, 0, d, 0, 0, 0, d};
  std::vector<double> kn_list{kn, kn, kn}, kt_list{kt, kt, kt};
};

TEST(StiffnessTensor, SimpleCubicComponents) {
  const SimpleCubic s;
  const StiffnessTensor c = stiffness_tensor(s.branch, s.kn_list, s.kt_list, s.d * s.d * s.d);
  EXPECT_NEAR(c(2, 2, 2, 2), s.kn / s.d, 1e-9 * s.kn / s.d);
  EXPECT_NEAR(c(0, 0, 0, 0), s.kn / s.d, 1e-9 * s.kn / s.d);
  EXPECT_NEAR(c(2, 0, 2, 0), s.kt / s.d, 1e-9 * s.kt / s.d);  // branch z, force x
  EXPECT_NEAR(c(0, 2, 0, 2), s.kt / s.d, 1e-9 * s.kt / s.d);
  EXPECT_NEAR(c(0, 0, 2, 2), 0.0, 1e-9);
  const double rho = 1500.0;
  const ElasticWaveSpeeds v = elastic_wave_speeds(c, rho);
  EXPECT_NEAR(v.vp_z, std::sqrt(s.kn / (s.d * rho)), 1e-9);
  EXPECT_NEAR(v.vs_z, std::sqrt(s.kt / (s.d * rho)), 1e-9);
  EXPECT_NEAR(v.vp_x, v.vp_z, 1e-9);
  EXPECT_NEAR(v.vs_x, v.vs_z, 1e-9);
}

TEST(StiffnessTensor, WeightsScaleEachContact) {
  const SimpleCubic s;
  const std::vector<double> weights{1.0, 1.0, 0.5};  // half of the z contact in the volume
  const StiffnessTensor c =
      stiffness_tensor(s.branch, s.kn_list, s.kt_list, weights, s.d * s.d * s.d);
  EXPECT_NEAR(c(2, 2, 2, 2), 0.5 * s.kn / s.d, 1e-9 * s.kn / s.d);
  EXPECT_NEAR(c(0, 0, 0, 0), s.kn / s.d, 1e-9 * s.kn / s.d);
  EXPECT_THROW(stiffness_tensor(s.branch, s.kn_list, s.kt_list, std::vector<double>{1.0}, 1.0),
               std::invalid_argument);
}

TEST(BulkStiffness, FixedEndLayersDoNotDiluteTheBulk) {
  // A simple cubic column of four layers, one particle each, periodic in x and y (contacts
  // with its own images), layers 0 and 3 fixed: the bulk is that of the infinite lattice.
  const double d = 2e-3, kn = 1e5, a = 1e-3, rho = 2000.0;
  const std::vector<double> radius(4, a);
  const std::vector<std::int32_t> layer{0, 1, 2, 3};
  const std::vector<std::uint8_t> fixed{1, 0, 0, 1};
  std::vector<std::int64_t> pairs;
  std::vector<double> branch;
  for (std::int64_t i = 0; i < 4; ++i) {
    pairs.insert(pairs.end(), {i, i, i, i});
    branch.insert(branch.end(), {d, 0, 0, 0, d, 0});
  }
  for (std::int64_t i = 0; i < 3; ++i) {
    pairs.insert(pairs.end(), {i, i + 1});
    branch.insert(branch.end(), {0, 0, -d});
  }
  const std::vector<double> kn_list(pairs.size() / 2, kn), kt_list(pairs.size() / 2, 0.0);
  const BulkStiffness b =
      bulk_stiffness(radius, layer, fixed, pairs, branch, kn_list, kt_list, d * d, d, rho);
  EXPECT_NEAR(b.volume, 2 * d * d * d, 1e-20);
  EXPECT_NEAR(b.c(2, 2, 2, 2), kn / d, 1e-9 * kn / d);
  EXPECT_NEAR(b.c(0, 0, 0, 0), kn / d, 1e-9 * kn / d);
  const double bulk = rho * 4.0 / 3.0 * M_PI * a * a * a / (d * d * d);
  EXPECT_NEAR(b.bulk_density, bulk, 1e-9 * bulk);
  EXPECT_NEAR(b.speed.vp_z, std::sqrt(kn / d / bulk), 1e-9);
}

}  // namespace
}  // namespace granwave
