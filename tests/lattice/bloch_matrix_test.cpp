// K(k) itself: Hermitian, positive semi-definite, translations free at k = 0, and the
// closed forms of a straight chain of spheres.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "granwave/lattice/hermitian_eigen.hpp"
#include "lattice_fixture.hpp"

namespace granwave {
namespace {

double max_abs(const Matrix6& a) {
  double m = 0.0;
  for (const Complex& z : a.a) m = std::max(m, std::abs(z));
  return m;
}

Matrix6 identity() {
  Matrix6 one;
  for (int d = 0; d < 6; ++d) one(d, d) = 1.0;
  return one;
}

TEST(BlochMatrix, HermitianAndPositiveSemiDefinite) {
  const BravaisLattice lattice = test::reference_lattice();
  const double edge = M_PI / test::layer_spacing();
  for (double ratio : {0.0, 0.2, 1.0})
    for (const Vec3& k :
         {Vec3{0, 0, 0.3 * edge}, Vec3{0, 0, edge}, Vec3{0.7 * edge, 0.2 * edge, 0},
          Vec3{1.1 * edge, -0.4 * edge, 0.9 * edge}, Vec3{3.0 * edge, 2.0 * edge, -5.0 * edge}}) {
      const Matrix6 K = bloch_stiffness(lattice.star, test::reference_parameters(ratio), k);
      const double scale = max_abs(K);
      ASSERT_GT(scale, 0.0);
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c)
          EXPECT_LE(std::abs(K(r, c) - std::conj(K(c, r))), 1e-14 * scale) << r << "," << c;
      const Eigenpairs6 e = solve_generalized_hermitian(K, identity());
      EXPECT_GE(e.values[0], -1e-12 * scale) << "kt/kn " << ratio;
    }
}

TEST(BlochMatrix, PreloadMakesTransverseTranslationsSofter) {
  const BravaisLattice lattice = test::reference_lattice();
  BlochParameters p = test::reference_parameters(0.0);
  const Vec3 k{0, 0, 500.0};
  const Matrix6 plain = bloch_stiffness(lattice.star, p, k);
  p.preload = p.kn * test::kOverlap;
  const Matrix6 loaded = bloch_stiffness(lattice.star, p, k);
  // Along z, each of the four inclined bonds has 1 - e_z^2 = 1/2 and 2 (1 - cos kh).
  const double theta = k.z * test::layer_spacing();
  const double expected =
      -4.0 * 2.0 * (1.0 - std::cos(theta)) * 0.5 * p.preload / test::kContactDistance;
  EXPECT_NEAR((loaded(2, 2) - plain(2, 2)).real(), expected, 1e-12 * std::abs(expected));
}

TEST(BlochMatrix, TranslationsAreFreeAtZeroWaveVector) {
  const BravaisLattice lattice = test::reference_lattice();
  for (double ratio : {0.0, 0.2, 1.0, 2.0}) {
    const BlochParameters p = test::reference_parameters(ratio);
    const Eigenpairs6 e =
        solve_generalized_hermitian(bloch_stiffness(lattice.star, p, Vec3{}), bloch_mass(p));
    const double scale = std::max(e.values[5], p.kn / p.mass);
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE(std::abs(e.values[j]), 1e-12 * scale) << "kt/kn " << ratio;
      double rotation = 0.0;
      for (int d = 3; d < 6; ++d) rotation += p.inertia * std::norm(e.vectors(d, j));
      if (ratio > 0.0) {
        EXPECT_LT(rotation, 1e-12);
      }
    }
    // The spins of a uniformly rotating lattice are frustrated by all 12 contacts: each
    // stretches its spring by 2 a' phi across e and resists with lever a', 2 a'^2 k_t (1 - e e);
    // the sum of 1 - e e over the 12 is 8 (cubic symmetry).
    const double rotational = 8.0 * 2.0 * p.lever * p.lever * p.kt / p.inertia;
    for (int j = 3; j < 6; ++j) EXPECT_NEAR(e.values[j], rotational, 1e-12 * scale);
  }
}

// A straight chain along z: longitudinal omega^2 = 4 k_n/m sin^2(theta/2); per transverse
// direction a rolling mode at omega = 0 and omega^2 = 2 k_t [(1 - cos)/m + a'^2 (1 + cos)/I];
// twisting is free.
TEST(BlochMatrix, StraightChainClosedForm) {
  const double s = test::kContactDistance;
  const BondStar chain{{Vec3{0, 0, s}}};
  const BlochParameters p = test::reference_parameters(0.3);
  for (double theta : {0.1, 0.9, 2.0, M_PI}) {
    const Eigenpairs6 e = solve_generalized_hermitian(
        bloch_stiffness(chain, p, Vec3{0, 0, theta / s}), bloch_mass(p));
    std::array<double, 6> expected = {0.0,
                                      0.0,
                                      0.0,
                                      4.0 * p.kn / p.mass * std::pow(std::sin(0.5 * theta), 2),
                                      2.0 * p.kt *
                                          ((1.0 - std::cos(theta)) / p.mass +
                                           p.lever * p.lever * (1.0 + std::cos(theta)) / p.inertia),
                                      0.0};
    expected[5] = expected[4];
    std::sort(expected.begin(), expected.end());
    for (int j = 0; j < 6; ++j)
      EXPECT_NEAR(e.values[j], expected[j], 1e-10 * expected[5])
          << "theta " << theta << " mode " << j;
  }
}

}  // namespace
}  // namespace granwave
