// The loose cubic start of thesis 4.2: sites, ids and layers, no overlap at the start, the
// Gaussian velocities' deviation and zero total momentum, and the seeds.
#include "granwave/packing/random_loose.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace granwave {
namespace {

// Thesis 4.2's radii scaled to a 1 mm mean: std 0.1443 mm, cut at 0.6 and 1.5 mm.
RadiusDistribution thesis_radii() {
  RadiusDistribution d;
  d.law = RadiusLaw::gaussian;
  d.mean = 1e-3;
  d.std_dev = 0.14426e-3;
  d.min_radius = 0.6e-3;
  d.max_radius = 1.5e-3;
  return d;
}

RandomLooseSpec loose(int nx, int ny, int layers) {
  RandomLooseSpec spec;
  spec.nx = nx;
  spec.ny = ny;
  spec.layers = layers;
  spec.radii = thesis_radii();
  spec.velocity_std = 0.1;
  spec.fixed_layers = {};
  return spec;
}

// The smallest surface gap over all pairs, periodic images by the nearest image.
double smallest_gap(const Packing& packing) {
  const ParticleStore& p = packing.particles;
  double gap = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      Vec3 d = p.position(i) - p.position(j);
      for (int k = 0; k < 3; ++k)
        if (packing.box.periodic[k]) {
          const double length = packing.box.length(k);
          d[k] -= length * std::round(d[k] / length);
        }
      gap = std::min(gap, norm(d) - p.radius[i] - p.radius[j]);
    }
  return gap;
}

TEST(RandomLoose, SitesIdsAndLayersOfTheCubicLattice) {
  RandomLooseSpec spec = loose(3, 4, 5);
  spec.fixed_layers = {0, -1};
  const Packing packing = build_random_loose(spec);
  const ParticleStore& p = packing.particles;
  const double s = 2.2 * 1.5e-3;  // the default spacing: 2.2 x the largest possible radius
  ASSERT_EQ(p.size(), 60u);
  EXPECT_EQ(packing.n_layers, 5);
  EXPECT_DOUBLE_EQ(packing.layer_spacing, s);
  EXPECT_DOUBLE_EQ(packing.box.length(0), 3 * s);
  EXPECT_DOUBLE_EQ(packing.box.length(1), 4 * s);
  EXPECT_DOUBLE_EQ(packing.box.length(2), 5 * s);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int x = static_cast<int>(i % 3), y = static_cast<int>(i / 3 % 4),
              l = static_cast<int>(i / 12);
    EXPECT_EQ(p.id[i], static_cast<GlobalId>(i));
    EXPECT_EQ(p.layer[i], l);
    EXPECT_DOUBLE_EQ(p.r[0][i], (x + 0.5) * s);
    EXPECT_DOUBLE_EQ(p.r[1][i], (y + 0.5) * s);
    EXPECT_DOUBLE_EQ(p.r[2][i], (l + 0.5) * s);
    EXPECT_DOUBLE_EQ(packing.layer_z[l], (l + 0.5) * s);
    const bool end = l == 0 || l == 4;
    EXPECT_EQ(p.fixed[i] != 0, end);
    if (end) {
      EXPECT_EQ(norm(p.velocity(i)), 0.0) << "fixed particle " << i << " moves";
    }
  }
}

TEST(RandomLoose, NoTwoParticlesOverlapAtTheStart) {
  RandomLooseSpec spec = loose(6, 6, 6);
  spec.periodic = {true, true, true};
  EXPECT_GT(smallest_gap(build_random_loose(spec)), 0.0);
  // Sites only just wider than the largest diameter: the gaps shrink but stay open.
  spec.spacing = 2.0 * 1.5e-3 * (1.0 + 1e-9);
  const double gap = smallest_gap(build_random_loose(spec));
  EXPECT_GT(gap, 0.0);
  EXPECT_LT(gap, 0.5e-3);
  spec.spacing = 2.0 * 1.5e-3;
  EXPECT_THROW(build_random_loose(spec), std::invalid_argument);
}

// 8000 mobile particles: each component's sample deviation within 5 standard errors
// (sigma / sqrt(2n)) of velocity_std, and the total momentum zero to rounding.
TEST(RandomLoose, GaussianVelocitiesWithZeroTotalMomentum) {
  RandomLooseSpec spec = loose(20, 20, 20);
  spec.velocity_std = 0.25;
  const Packing packing = build_random_loose(spec);
  const ParticleStore& p = packing.particles;
  const double n = static_cast<double>(p.size());
  for (int d = 0; d < 3; ++d) {
    double momentum = 0.0, momentum_scale = 0.0, sum2 = 0.0, sum4 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      momentum += p.mass[i] * p.v[d][i];
      momentum_scale += p.mass[i] * std::abs(p.v[d][i]);
      sum2 += p.v[d][i] * p.v[d][i];
      sum4 += std::pow(p.v[d][i], 4);
    }
    EXPECT_LT(std::abs(momentum), 1e-14 * momentum_scale) << "axis " << d;
    const double variance = sum2 / n;  // about the mean, which is zero by mass and by count
    EXPECT_NEAR(std::sqrt(variance), 0.25, 5.0 * 0.25 / std::sqrt(2.0 * n)) << "axis " << d;
    EXPECT_NEAR(sum4 / n / (variance * variance), 3.0, 5.0 * std::sqrt(96.0 / n)) << "axis " << d;
  }
}

TEST(RandomLoose, FixedParticlesStayOutOfTheMomentumBalance) {
  RandomLooseSpec spec = loose(4, 4, 6);
  spec.fixed_layers = {0, -1};
  const ParticleStore& p = build_random_loose(spec).particles;
  Vec3 momentum, scale;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      momentum[d] += p.mass[i] * p.v[d][i];
      scale[d] += p.mass[i] * std::abs(p.v[d][i]);
    }
  for (int d = 0; d < 3; ++d) {
    EXPECT_GT(scale[d], 0.0);
    EXPECT_LT(std::abs(momentum[d]), 1e-14 * scale[d]);
  }
}

TEST(RandomLoose, SameSeedsSameBitsEachSeedItsOwnDraw) {
  const RandomLooseSpec spec = loose(4, 4, 6);
  const ParticleStore a = build_random_loose(spec).particles;
  const ParticleStore b = build_random_loose(spec).particles;
  RandomLooseSpec other_velocities = spec, other_radii = spec;
  other_velocities.velocity_seed = 2;
  other_radii.radius_seed = 2;
  const ParticleStore v = build_random_loose(other_velocities).particles;
  const ParticleStore r = build_random_loose(other_radii).particles;
  int same_velocity = 0, same_radius = 0, same_radius_other_velocities = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.radius[i]), std::bit_cast<std::uint64_t>(b.radius[i]));
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.v[d][i]), std::bit_cast<std::uint64_t>(b.v[d][i]));
      same_velocity += a.v[d][i] == v.v[d][i];
    }
    same_radius += a.radius[i] == r.radius[i];
    same_radius_other_velocities += a.radius[i] == v.radius[i];
  }
  EXPECT_EQ(same_velocity, 0);
  EXPECT_EQ(same_radius, 0);
  EXPECT_EQ(same_radius_other_velocities, static_cast<int>(a.size()));
}

TEST(RandomLoose, SlabsBuiltApartGiveTheWholeLatticesBits) {
  // What ranks of uneven slabs build: radii, velocities (the momentum removal counts the
  // whole lattice) and ids equal the whole build's, particle for particle.
  RandomLooseSpec spec = loose(3, 2, 7);
  spec.fixed_layers = {0};
  const ParticleStore whole = build_random_loose(spec).particles;
  const int bounds[] = {0, 1, 4, 4, 7};  // an empty slab too
  std::size_t next = 0;
  for (int k = 0; k + 1 < 5; ++k) {
    const Packing slab = build_random_loose_layers(spec, bounds[k], bounds[k + 1]);
    EXPECT_EQ(slab.n_layers, 7);
    EXPECT_EQ(slab.layer_z.size(), 7u);
    const ParticleStore& p = slab.particles;
    ASSERT_EQ(p.n_local(), std::size_t(6 * (bounds[k + 1] - bounds[k])));
    for (std::size_t i = 0; i < p.n_local(); ++i, ++next) {
      EXPECT_EQ(p.id[i], whole.id[next]);
      EXPECT_EQ(p.layer[i], bounds[k] + int(i / 6));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(p.radius[i]),
                std::bit_cast<std::uint64_t>(whole.radius[next]));
      for (int d = 0; d < 3; ++d) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(p.v[d][i]),
                  std::bit_cast<std::uint64_t>(whole.v[d][next]));
        EXPECT_EQ(p.r[d][i], whole.r[d][next]);
      }
    }
  }
  EXPECT_EQ(next, whole.n_local());
  EXPECT_THROW(build_random_loose_layers(spec, 5, 8), std::invalid_argument);
  EXPECT_THROW(build_random_loose_layers(spec, 4, 3), std::invalid_argument);
}

TEST(RandomLoose, ImpossibleLatticesAreRefused) {
  EXPECT_THROW(build_random_loose(loose(4, 4, 1)), std::invalid_argument);
  EXPECT_THROW(build_random_loose(loose(0, 4, 4)), std::invalid_argument);
  RandomLooseSpec spec = loose(4, 4, 4);
  spec.fixed_layers = {4};
  EXPECT_THROW(build_random_loose(spec), std::invalid_argument);
}

}  // namespace
}  // namespace granwave
