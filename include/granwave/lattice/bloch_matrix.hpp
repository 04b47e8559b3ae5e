#pragma once
// The Bloch problem of a Bravais lattice of equal spheres with translations and rotations
// (physics.md 10, thesis eqs. 3.10-3.16): [K(k) - omega^2 M] U0 = 0 with
// U0 = (u_x, u_y, u_z, phi_x, phi_y, phi_z). K is linearised from granwave's own contact
// law (docs/theory.md), so that it describes the DEM at small amplitude: relative contact
// displacement d = u_p - u_q - a' e x (phi_p + phi_q) with lever a' = s/2, force
// -(k_n n n + k_t (1 - n n)) d, torque a' e x force, where e is the unit bond vector from
// p to its neighbour q at distance s.
#include <array>
#include <complex>
#include <vector>

#include "granwave/core/vec3.hpp"

namespace granwave {

using Complex = std::complex<double>;

// A dense 6x6 complex matrix, column-major (as LAPACK wants it).
struct Matrix6 {
  std::array<Complex, 36> a{};
  Complex& operator()(int row, int col) { return a[col * 6 + row]; }
  const Complex& operator()(int row, int col) const { return a[col * 6 + row]; }
};

// One particle per cell: the centre-to-centre vectors to half of its neighbours, one of
// each +-e pair (the other half follows by inversion symmetry of a Bravais lattice).
struct BondStar {
  std::vector<Vec3> bonds;
};

struct BlochParameters {
  double kn = 0.0;       // normal contact stiffness [N/m]
  double kt = 0.0;       // tangential contact stiffness [N/m]; 0 = frictionless
  double mass = 0.0;     // [kg]
  double inertia = 0.0;  // moment of inertia [kg m^2]
  double lever = 0.0;    // centre-to-contact distance a' [m]
  // Normal force f0 the contacts carry at rest (compression > 0) [N]. It adds the
  // geometric stiffness -f0/s (1 - e e) to the translations; 0 is the thesis's model.
  double preload = 0.0;
};

// K(k) for wave vector k [rad/m]: Hermitian, positive semi-definite for preload = 0.
Matrix6 bloch_stiffness(const BondStar& star, const BlochParameters& p, const Vec3& k);

// diag(m, m, m, I, I, I).
Matrix6 bloch_mass(const BlochParameters& p);

}  // namespace granwave
