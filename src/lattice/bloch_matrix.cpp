#include "granwave/lattice/bloch_matrix.hpp"

#include <cmath>

namespace granwave {

namespace {

// [e x]: the matrix of v -> e x v.
std::array<std::array<double, 3>, 3> cross_matrix(const Vec3& e) {
  return {{{0.0, -e.z, e.y}, {e.z, 0.0, -e.x}, {-e.y, e.x, 0.0}}};
}

}  // namespace

Matrix6 bloch_stiffness(const BondStar& star, const BlochParameters& p, const Vec3& k) {
  Matrix6 K;
  for (const Vec3& bond : star.bonds) {
    const double s = std::sqrt(dot(bond, bond));
    const Vec3 e = bond * (1.0 / s);
    const double theta = dot(k, bond);
    // The pair +-e together: (1 - z) + (1 - z*) = 2 (1 - cos), (1 + z) + (1 + z*) =
    // 2 (1 + cos), and the translation-rotation coupling, odd in e, leaves 2 i sin.
    const double c1 = 2.0 * (1.0 - std::cos(theta));
    const double c2 = 2.0 * (1.0 + std::cos(theta));
    const Complex coupling(0.0, -2.0 * std::sin(theta) * p.lever * p.kt);
    const auto r = cross_matrix(e);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const double nn = e[a] * e[b];
        const double projector = (a == b ? 1.0 : 0.0) - nn;
        K(a, b) += c1 * (p.kn * nn + (p.kt - p.preload / s) * projector);
        K(3 + a, 3 + b) += c2 * p.lever * p.lever * p.kt * projector;
        // Force from the spins: -(1 + z) k_t a' [e x]; torque from the translations:
        // (1 - z) a' k_t [e x]. Summed over the pair both give -2 i sin a' k_t [e x].
        K(a, 3 + b) += coupling * r[a][b];
        K(3 + a, b) += coupling * r[a][b];
      }
  }
  return K;
}

Matrix6 bloch_mass(const BlochParameters& p) {
  Matrix6 M;
  for (int d = 0; d < 3; ++d) {
    M(d, d) = p.mass;
    M(3 + d, 3 + d) = p.inertia;
  }
  return M;
}

}  // namespace granwave
