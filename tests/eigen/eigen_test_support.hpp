#pragma once
// Small packings with spectra known in closed form, shared by the eigen tests.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "granwave/eigen/dense_baseline.hpp"
#include "granwave/packing/fcc_bar.hpp"

namespace granwave::eigen_test {

inline constexpr double kRadius = 1.0e-3, kOverlap = 1.0e-6, kDensity = 2000.0;
inline constexpr double kKn = 1.0e5;

inline double particle_mass() {
  return kDensity * 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius;
}

// `n` spheres on the z axis touching with overlap kOverlap; the two ends fixed.
inline Packing fixed_chain(int n) {
  Packing p;
  const double s = 2.0 * kRadius - kOverlap;
  for (int i = 0; i < n; ++i) {
    ParticleSpec spec;
    spec.id = i;
    spec.layer = i;
    spec.fixed = i == 0 || i == n - 1;
    spec.radius = kRadius;
    spec.density = kDensity;
    spec.position = {0.0, 0.0, (i + 0.5) * s};
    p.particles.add_local(spec);
    p.layer_z.push_back((i + 0.5) * s);
  }
  p.n_layers = n;
  p.layer_spacing = s;
  p.box.lo = {-s, -s, 0.0};
  p.box.hi = {s, s, n * s};
  return p;
}

// Fixed-fixed chain of n particles: omega^2 = 4 k/m sin^2(j pi / (2 (n - 1))), j = 1..n-2,
// with k = kn along z and k = kt along x and y.
inline std::vector<double> chain_eigenvalues(int n, double kn, double kt) {
  std::vector<double> out;
  for (double k : {kn, kt, kt})
    for (int j = 1; j <= n - 2; ++j) {
      const double s = std::sin(j * std::numbers::pi / (2.0 * (n - 1)));
      out.push_back(4.0 * k / particle_mass() * s * s);
    }
  std::sort(out.begin(), out.end());
  return out;
}

inline Packing periodic_fcc(int nx, int ny, int layers) {
  FccBarSpec spec;
  spec.nx = nx;
  spec.ny = ny;
  spec.layers = layers;
  spec.radius = kRadius;
  spec.overlap = kOverlap;
  spec.density = kDensity;
  spec.periodic = {true, true, true};
  spec.fixed_layers = {};
  return build_fcc_bar(spec);
}

// Bloch frequencies of the periodic bar: for every wave vector the box allows,
// k = 2 pi (p / (nx s), q / (ny s), r / (layers h)), the eigenvalues of the 3 x 3
// dynamical matrix (kn/m) sum over the 12 neighbours d of (1 - cos k.d) n n.
inline std::vector<double> fcc_bloch_eigenvalues(int nx, int ny, int layers) {
  const double s = 2.0 * kRadius - kOverlap, h = s / std::sqrt(2.0);
  std::vector<std::array<double, 3>> neighbours;
  for (int sign : {-1, 1}) {
    neighbours.push_back({sign * s, 0.0, 0.0});
    neighbours.push_back({0.0, sign * s, 0.0});
  }
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) neighbours.push_back({sx * s / 2, sy * s / 2, sz * h});
  const double two_pi = 2.0 * std::numbers::pi;
  std::vector<double> out;
  for (int p = 0; p < nx; ++p)
    for (int q = 0; q < ny; ++q)
      for (int r = 0; r < layers; ++r) {
        const std::array<double, 3> k{two_pi * p / (nx * s), two_pi * q / (ny * s),
                                      two_pi * r / (layers * h)};
        std::vector<double> d(9, 0.0);
        for (const auto& v : neighbours) {
          const double weight = (1.0 - std::cos(k[0] * v[0] + k[1] * v[1] + k[2] * v[2])) * kKn /
                                particle_mass() / (s * s);
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) d[a * 3 + b] += weight * v[a] * v[b];
        }
        for (double w : dense_eigenvalues(d, {1.0, 1.0, 1.0})) out.push_back(w);
      }
  std::sort(out.begin(), out.end());
  return out;
}

// |a_i - b_i| <= tol * max(|b_i|, floor) for sorted spectra of equal length.
inline void expect_same_spectrum(const std::vector<double>& a, const std::vector<double>& b,
                                 double tol, double floor) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR(a[i], b[i], tol * std::max(std::abs(b[i]), floor)) << "eigenvalue " << i;
}

}  // namespace granwave::eigen_test
