// Dispersion branches of the FCC bar: long-wave slopes against validation.md and the
// analysis layer's stiffness tensor, the sqrt(1 + k_t/k_n) law, and closed forms along z
// that the tracked P and R_p branches must follow through their crossings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "granwave/analysis/stiffness_tensor.hpp"
#include "granwave/lattice/hermitian_eigen.hpp"
#include "lattice_fixture.hpp"

namespace granwave {
namespace {

const Vec3 kZ{0, 0, 1};

// Exact frictionless speeds along z of the lattice: V_p^2 = C_zzzz / rho_bulk = k_n s^2 / m
// and V_s = V_p / sqrt(2) (validation.md's 218.51 and 154.51 m/s for s = 2a).
double exact_vp(double s) { return s * std::sqrt(test::kKn / test::reference_parameters(0).mass); }

TEST(Dispersion, FrictionlessSlopesAreTheValidationSpeeds) {
  const BravaisLattice lattice = test::reference_lattice();
  const LongWaveSpeeds v = long_wave_speeds(lattice.star, test::reference_parameters(0.0), kZ);
  const double vp = exact_vp(test::kContactDistance);
  std::printf("Bloch slopes along z: P %.6f m/s, S %.6f %.6f m/s\n", v.p, v.s[0], v.s[1]);
  EXPECT_NEAR(v.p, vp, 1e-6 * vp);
  EXPECT_NEAR(v.s[0], vp / std::sqrt(2.0), 1e-6 * vp);
  EXPECT_NEAR(v.s[1], vp / std::sqrt(2.0), 1e-6 * vp);
  // validation.md, with s = 2a: 218.51 and 154.51 m/s.
  const LongWaveSpeeds touching = long_wave_speeds(fcc_square_layers(2.0 * test::kRadius).star,
                                                   test::reference_parameters(0.0), kZ);
  EXPECT_NEAR(touching.p, 218.51, 0.005);
  EXPECT_NEAR(touching.s[0], 154.51, 0.005);
}

TEST(Dispersion, SlopesScaleWithSquareRootOfOnePlusKtOverKn) {
  const BravaisLattice lattice = test::reference_lattice();
  const LongWaveSpeeds v0 = long_wave_speeds(lattice.star, test::reference_parameters(0.0), kZ);
  for (double ratio : {0.2, 0.5, 1.0, 1.5, 2.0}) {
    const LongWaveSpeeds v = long_wave_speeds(lattice.star, test::reference_parameters(ratio), kZ);
    const double factor = std::sqrt(1.0 + ratio);
    EXPECT_NEAR(v.p, v0.p * factor, 1e-6 * v.p) << ratio;
    EXPECT_NEAR(v.s[0], v0.s[0] * factor, 1e-6 * v.s[0]) << ratio;
    EXPECT_NEAR(v.s[1], v0.s[1] * factor, 1e-6 * v.s[1]) << ratio;
  }
}

// Christoffel speeds of the analysis layer's stiffness tensor, built from the same bonds
// (each contact once, volume per particle = primitive cell).
std::array<double, 3> tensor_speeds(const BravaisLattice& lattice, const BlochParameters& p,
                                    const Vec3& direction) {
  std::vector<double> branch, kn, kt;
  for (const Vec3& b : lattice.star.bonds) {
    branch.insert(branch.end(), {b.x, b.y, b.z});
    kn.push_back(p.kn);
    kt.push_back(p.kt);
  }
  const auto& a = lattice.primitive;
  const double volume = dot(a[0], cross(a[1], a[2]));
  const StiffnessTensor c = stiffness_tensor(branch, kn, kt, volume);
  const double rho_bulk = p.mass / volume;
  const double length = std::sqrt(dot(direction, direction));
  Matrix6 gamma, one;
  for (int b = 0; b < 3; ++b)
    for (int d = 0; d < 3; ++d)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          gamma(b, d) += c(i, b, j, d) * direction[i] * direction[j] / (length * length * rho_bulk);
  for (int d = 0; d < 6; ++d) one(d, d) = 1.0;
  for (int d = 3; d < 6; ++d) gamma(d, d) = -1.0;  // parks the unused half below
  const Eigenpairs6 e = solve_generalized_hermitian(gamma, one);
  return {std::sqrt(e.values[3]), std::sqrt(e.values[4]), std::sqrt(e.values[5])};
}

TEST(Dispersion, PreloadSoftensThePWaveByTheGeometricStiffness) {
  // Along z each inclined bond has 1 - e_z^2 = e_z^2 = 1/2, so the preload f0 enters as
  // k_n + k_t -> k_n + k_t - f0/s: V_p = s sqrt((k_n + k_t - f0/s)/m).
  const BravaisLattice lattice = test::reference_lattice();
  BlochParameters p = test::reference_parameters(0.2);
  p.preload = p.kn * test::kOverlap;
  const double s = test::kContactDistance;
  const double expected = s * std::sqrt((p.kn + p.kt - p.preload / s) / p.mass);
  EXPECT_NEAR(long_wave_speeds(lattice.star, p, kZ).p, expected, 1e-6 * expected);
}

TEST(Dispersion, LongWaveLimitIsTheStiffnessTensorWithoutTangentialSprings) {
  const BravaisLattice lattice = test::reference_lattice();
  const BlochParameters p = test::reference_parameters(0.0);
  for (const Vec3& d :
       {Vec3{0, 0, 1}, Vec3{1, 0, 0}, Vec3{1, 1, 1}, Vec3{1, 2, 3}, Vec3{-0.3, 0.8, 0.1}}) {
    const LongWaveSpeeds v = long_wave_speeds(lattice.star, p, d);
    const auto t = tensor_speeds(lattice, p, d);
    EXPECT_NEAR(v.s[0], t[0], 1e-6 * t[2]) << d.x << " " << d.y << " " << d.z;
    EXPECT_NEAR(v.s[1], t[1], 1e-6 * t[2]);
    EXPECT_NEAR(v.p, t[2], 1e-6 * t[2]);
  }
}

TEST(Dispersion, FreeSpinsSoftenTheAffineShearSpeed) {
  // With k_t > 0 the affine tensor misses the spins: along z it gives P exactly (the
  // spins do not couple to it) but S too fast, sqrt(1 + 3 k_t/k_n) instead of sqrt(1 + k_t/k_n).
  const BravaisLattice lattice = test::reference_lattice();
  const BlochParameters p = test::reference_parameters(0.5);
  const LongWaveSpeeds v = long_wave_speeds(lattice.star, p, kZ);
  const auto t = tensor_speeds(lattice, p, kZ);
  EXPECT_NEAR(v.p, t[2], 1e-6 * t[2]);
  const double frictionless_s = exact_vp(test::kContactDistance) / std::sqrt(2.0);
  EXPECT_NEAR(t[0], frictionless_s * std::sqrt(2.5), 1e-6 * t[0]);
  EXPECT_NEAR(v.s[0], frictionless_s * std::sqrt(1.5), 1e-6 * t[0]);
}

TEST(Dispersion, ZoneEdgeAlongZIsPiOverLayerSpacing) {
  const BravaisLattice lattice = test::reference_lattice();
  EXPECT_NEAR(zone_edge(lattice, kZ), M_PI / test::layer_spacing(), 1e-9 / test::layer_spacing());
  // Along x (a <110> axis) the zone ends at the K point, 3/4 of 2 pi sqrt 2 / (s sqrt 2 ...).
  const double cube = test::kContactDistance * std::sqrt(2.0);
  EXPECT_NEAR(zone_edge(lattice, Vec3{1, 0, 0}), 0.75 * std::sqrt(2.0) * 2.0 * M_PI / cube, 1e-6);
}

// Along z the P branch (u_z) and the R_p branch (phi_z) decouple from everything else:
// omega_P^2 = 8 (k_n + k_t)/m sin^2(k h / 2), omega_Rp^2 = a'^2 k_t (12 + 4 cos k h)/I,
// h the layer spacing. For k_t/k_n = 0.2 both cross the S and R_s branches.
class AlongZ : public ::testing::TestWithParam<double> {};

TEST_P(AlongZ, TrackedBranchesFollowTheirClosedFormsThroughCrossings) {
  const double ratio = GetParam();
  const BravaisLattice lattice = test::reference_lattice();
  const BlochParameters p = test::reference_parameters(ratio);
  const double h = test::layer_spacing();
  const Dispersion d = compute_dispersion(lattice.star, p, kZ, zone_edge(lattice, kZ), 201);
  auto count = [&](const char* name) { return std::count(d.labels.begin(), d.labels.end(), name); };
  ASSERT_EQ(count("P"), 1);
  ASSERT_EQ(count("S"), 2);
  ASSERT_EQ(count("R_s"), 2);
  ASSERT_EQ(count("R_p"), 1);
  const int P = std::find(d.labels.begin(), d.labels.end(), "P") - d.labels.begin();
  const int Rp = std::find(d.labels.begin(), d.labels.end(), "R_p") - d.labels.begin();
  int crossings = 0;
  for (std::size_t i = 0; i < d.k.size(); ++i) {
    const double wp = std::sqrt(8.0 * (p.kn + p.kt) / p.mass) * std::sin(0.5 * d.k[i] * h);
    const double wr =
        std::sqrt(p.lever * p.lever * p.kt * (12.0 + 4.0 * std::cos(d.k[i] * h)) / p.inertia);
    EXPECT_NEAR(d.omega_at(i, P), wp, 1e-7 * wr) << "k " << d.k[i];
    EXPECT_NEAR(d.omega_at(i, Rp), wr, 1e-7 * wr) << "k " << d.k[i];
    EXPECT_NEAR(d.content[(i * kBranches + P) * 6 + 2], 1.0, 1e-9);
    EXPECT_NEAR(d.content[(i * kBranches + Rp) * 6 + 5], 1.0, 1e-9);
    if (i > 0)
      for (int b = 0; b < kBranches; ++b)
        if (b != P &&
            (d.omega_at(i, b) - d.omega_at(i, P)) * (d.omega_at(i - 1, b) - d.omega_at(i - 1, P)) <
                0)
          ++crossings;
  }
  if (ratio == 0.2) {
    EXPECT_GE(crossings, 2);  // the P branch passes others (thesis Fig. 3.4 right)
    // validation.md: the P branch ends near 54 kHz at the zone edge.
    EXPECT_NEAR(d.omega_at(d.k.size() - 1, P) / (2 * M_PI), 54e3, 0.5e3);
  }
}

// u_x couples to phi_y (and u_y to phi_x) along z: with A = 2 (1 - cos kh)(k_n + 3 k_t),
// C = a'^2 k_t (10 + 6 cos kh), |B| = 4 sqrt 2 a' k_t sin kh the 2x2 problem has the roots
// omega^2 = (A/m + C/I)/2 -+ sqrt((A/m - C/I)^2/4 + |B|^2/(m I)). The two never cross:
// the lower is S, the upper R_s.
TEST_P(AlongZ, ShearAndSpinBranchesAreTheCoupledPair) {
  const double ratio = GetParam();
  const BravaisLattice lattice = test::reference_lattice();
  const BlochParameters p = test::reference_parameters(ratio);
  const double h = test::layer_spacing();
  const Dispersion d = compute_dispersion(lattice.star, p, kZ, zone_edge(lattice, kZ), 101);
  for (std::size_t i = 0; i < d.k.size(); ++i) {
    const double kh = d.k[i] * h;
    const double A = 2.0 * (1.0 - std::cos(kh)) * (p.kn + 3.0 * p.kt) / p.mass;
    const double C = p.lever * p.lever * p.kt * (10.0 + 6.0 * std::cos(kh)) / p.inertia;
    const double B2 = 32.0 * std::pow(p.lever * p.kt * std::sin(kh), 2) / (p.mass * p.inertia);
    const double root = std::sqrt(0.25 * (A - C) * (A - C) + B2);
    const double lower = std::sqrt(std::max(0.0, 0.5 * (A + C) - root));
    const double upper = std::sqrt(0.5 * (A + C) + root);
    for (int b = 0; b < kBranches; ++b) {
      const double expected = d.labels[b] == "S" ? lower : upper;
      if (d.labels[b] == "S" || d.labels[b] == "R_s") {
        EXPECT_NEAR(d.omega_at(i, b), expected, 1e-7 * upper) << d.labels[b] << " k " << d.k[i];
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(KtOverKn, AlongZ, ::testing::Values(0.2, 1.0));

TEST(Dispersion, BranchesAreSmoothInGeneralDirection) {
  // Continuous labels: no branch jumps between neighbouring k by more than a fine step allows.
  const BravaisLattice lattice = test::reference_lattice();
  const Vec3 dir{1, 2, 3};
  const Dispersion d = compute_dispersion(lattice.star, test::reference_parameters(0.2), dir,
                                          zone_edge(lattice, dir), 401);
  double largest = 0.0;
  for (std::size_t i = 0; i < d.k.size(); ++i)
    for (int b = 0; b < kBranches; ++b) largest = std::max(largest, d.omega_at(i, b));
  for (std::size_t i = 1; i < d.k.size(); ++i)
    for (int b = 0; b < kBranches; ++b)
      EXPECT_LT(std::abs(d.omega_at(i, b) - d.omega_at(i - 1, b)), 0.02 * largest)
          << "branch " << d.labels[b] << " at k " << d.k[i];
}

}  // namespace
}  // namespace granwave
