// The frozen network and its stiffness blocks, checked without PETSc: rigid motions cost
// no energy, a pair of rotating spheres has its closed-form spectrum, and the block rows
// of any slab are the same numbers as those of the whole matrix.
#include "granwave/eigen/frozen_network.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "eigen_test_support.hpp"

namespace granwave {
namespace {

using namespace eigen_test;

// Two free spheres touching along z: the pair of thesis-style springs with rotations.
Packing sphere_pair() {
  Packing p;
  const double s = 2.0 * kRadius - kOverlap;
  for (int i = 0; i < 2; ++i) {
    ParticleSpec spec;
    spec.id = i;
    spec.layer = i;
    spec.radius = kRadius;
    spec.density = kDensity;
    spec.position = {0.0, 0.0, i * s};
    p.particles.add_local(spec);
    p.layer_z.push_back(i * s);
  }
  p.n_layers = 2;
  p.box.lo = {-s, -s, -s};
  p.box.hi = {s, s, 2 * s};
  return p;
}

TEST(FrozenNetwork, RigidMotionsOfAContactCostNoEnergy) {
  const SpringModel model{kKn, 0.3 * kKn, true};
  const Vec3 n = (1.0 / std::sqrt(3.0)) * Vec3{1.0, -1.0, 1.0};
  const double arm = kRadius - 0.5 * kOverlap;
  const ContactBlocks c = contact_blocks(model, n, arm, arm);
  // Pair displacement q = (u_i, theta_i, u_j, theta_j); K q for a rigid translation
  // (u_i = u_j = e) and a rigid rotation about the contact point (u = w x r, theta = w),
  // with r_i = +arm n, r_j = -arm n.
  const Vec3 w{0.2, 0.7, -0.4};
  const Vec3 ui = cross(w, arm * n), uj = cross(w, -arm * n);
  std::vector<double> translation{1, 2, 3, 0, 0, 0, 1, 2, 3, 0, 0, 0};
  std::vector<double> rotation{ui.x, ui.y, ui.z, w.x, w.y, w.z, uj.x, uj.y, uj.z, w.x, w.y, w.z};
  for (const auto& q : {translation, rotation})
    for (int a = 0; a < 6; ++a) {
      double f = 0.0;
      for (int b = 0; b < 6; ++b) f += c.self[a * 6 + b] * q[b] + c.partner[a * 6 + b] * q[6 + b];
      EXPECT_NEAR(f, 0.0, 1e-9 * kKn * 1e-3) << "row " << a;
    }
}

TEST(FrozenNetwork, RotatingPairHasClosedFormSpectrum) {
  // Along z: omega^2 = 2 kn/m; in x-theta_y and y-theta_x one mode each with
  // omega^2 = 2 kt (1/m + a'^2/I); the other 9 (rigid motions, rolling, twist) are zero.
  const double kt = 0.4 * kKn;
  const FrozenNetwork net = freeze_network(sphere_pair(), {kKn, kt, true});
  ASSERT_EQ(net.n_contacts, 1);
  const std::vector<double> lambda = dense_eigenvalues(dense_stiffness(net), mass_diagonal(net));
  const double m = particle_mass(), inertia = 0.4 * m * kRadius * kRadius;
  const double arm = kRadius - 0.5 * kOverlap;
  const double shear = 2.0 * kt * (1.0 / m + arm * arm / inertia);
  std::vector<double> expected(9, 0.0);
  expected.insert(expected.end(), {2.0 * kKn / m, shear, shear});
  std::sort(expected.begin(), expected.end());
  expect_same_spectrum(lambda, expected, 1e-10, 2.0 * kKn / m);
}

TEST(FrozenNetwork, RadiusLeverArmSetsTheRotationalStiffness) {
  // As above with the arm a (contact.lever_arm = "radius"), as the force pass then uses.
  const double kt = 0.4 * kKn;
  const FrozenNetwork net = freeze_network(sphere_pair(), {kKn, kt, true, LeverArm::radius});
  const std::vector<double> lambda = dense_eigenvalues(dense_stiffness(net), mass_diagonal(net));
  const double m = particle_mass(), inertia = 0.4 * m * kRadius * kRadius;
  const double shear = 2.0 * kt * (1.0 / m + kRadius * kRadius / inertia);
  std::vector<double> expected(9, 0.0);
  expected.insert(expected.end(), {2.0 * kKn / m, shear, shear});
  std::sort(expected.begin(), expected.end());
  expect_same_spectrum(lambda, expected, 1e-10, 2.0 * kKn / m);
}

TEST(FrozenNetwork, FixedParticlesAreRemovedAndFreeOnesOrderedByLayer) {
  const FrozenNetwork net = freeze_network(fixed_chain(7), {kKn, 0.0, false});
  EXPECT_EQ(net.n_blocks(), 5);
  EXPECT_EQ(net.n_dofs(), 15);
  EXPECT_EQ(net.n_contacts, 6);
  for (std::int64_t b = 0; b < net.n_blocks(); ++b) EXPECT_EQ(net.block_layer[b], b + 1);
}

TEST(FrozenNetwork, SlabRowsAreTheWholeMatrixRows) {
  const Packing packing = periodic_fcc(4, 4, 8);
  const FrozenNetwork net = freeze_network(packing, {kKn, 0.2 * kKn, true});
  EXPECT_EQ(net.n_contacts, 6 * 128);  // 12 per particle, each counted once
  const BlockRows whole = stiffness_rows(net, 0, net.n_blocks());
  for (int ranks = 1; ranks <= 4; ++ranks) {
    std::int64_t next = 0;
    for (int rank = 0; rank < ranks; ++rank) {
      const BlockRange range = slab_block_range(net, packing, rank, ranks);
      EXPECT_EQ(range.first, next);
      EXPECT_GT(range.end, range.first);
      next = range.end;
      const BlockRows part = stiffness_rows(net, range.first, range.end);
      for (std::int64_t r = 0; r < part.rows(); ++r) {
        const std::int64_t w = range.first + r;
        ASSERT_EQ(part.offset[r + 1] - part.offset[r], whole.offset[w + 1] - whole.offset[w]);
        for (std::int64_t e = 0; e < part.offset[r + 1] - part.offset[r]; ++e) {
          EXPECT_EQ(part.column[part.offset[r] + e], whole.column[whole.offset[w] + e]);
          for (int v = 0; v < 36; ++v)
            EXPECT_EQ(part.values[(part.offset[r] + e) * 36 + v],
                      whole.values[(whole.offset[w] + e) * 36 + v]);
        }
      }
    }
    EXPECT_EQ(next, net.n_blocks());
  }
}

TEST(FrozenNetwork, StiffnessIsSymmetricAndRowsSumToZeroWithoutFixedPartners) {
  const FrozenNetwork net = freeze_network(periodic_fcc(4, 4, 4), {kKn, 0.0, false});
  const std::vector<double> k = dense_stiffness(net);
  const std::int64_t n = net.n_dofs();
  for (std::int64_t i = 0; i < n; ++i) {
    double row = 0.0;
    for (std::int64_t j = 0; j < n; ++j) {
      EXPECT_NEAR(k[i * n + j], k[j * n + i], 1e-9 * kKn);
      row += k[i * n + j];
    }
    EXPECT_NEAR(row, 0.0, 1e-9 * kKn);  // a uniform translation is free
  }
}

}  // namespace
}  // namespace granwave
