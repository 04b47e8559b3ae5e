#pragma once
// The reference FCC case of validation.md as a Bloch problem: a = 1 mm, rho = 2000
// kg/m^3, k_n = 1e5 N/m, overlap 1e-6 m (contact distance s = 2a - delta, lever s/2).
#include <cmath>
#include <numbers>

#include "granwave/lattice/dispersion.hpp"
#include "granwave/lattice/fcc_lattice.hpp"

namespace granwave::test {

inline constexpr double kRadius = 1e-3, kOverlap = 1e-6, kDensity = 2000.0, kKn = 1e5;
inline constexpr double kContactDistance = 2.0 * kRadius - kOverlap;

inline BlochParameters reference_parameters(double kt_over_kn) {
  BlochParameters p;
  p.kn = kKn;
  p.kt = kt_over_kn * kKn;
  p.mass = kDensity * 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius;
  p.inertia = 0.4 * p.mass * kRadius * kRadius;
  p.lever = 0.5 * kContactDistance;
  return p;
}

inline BravaisLattice reference_lattice() { return fcc_square_layers(kContactDistance); }

inline double layer_spacing() { return kContactDistance / std::numbers::sqrt2; }

}  // namespace granwave::test
