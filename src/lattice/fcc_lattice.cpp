#include "granwave/lattice/fcc_lattice.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace granwave {

BravaisLattice fcc_square_layers(double s) {
  const double h = s / std::numbers::sqrt2;  // layer spacing
  BravaisLattice out;
  out.primitive = {Vec3{s, 0.0, 0.0}, Vec3{0.0, s, 0.0}, Vec3{0.5 * s, 0.5 * s, h}};
  out.star.bonds = {Vec3{s, 0.0, 0.0},          Vec3{0.0, s, 0.0},
                    Vec3{0.5 * s, 0.5 * s, h},  Vec3{-0.5 * s, 0.5 * s, h},
                    Vec3{0.5 * s, -0.5 * s, h}, Vec3{-0.5 * s, -0.5 * s, h}};
  return out;
}

BravaisLattice along_crystal_x(const BravaisLattice& lattice) {
  const auto turn = [](const Vec3& v) { return Vec3{v.y, v.z, v.x}; };
  BravaisLattice out = lattice;
  for (Vec3& a : out.primitive) a = turn(a);
  for (Vec3& b : out.star.bonds) b = turn(b);
  return out;
}

double zone_edge(const BravaisLattice& lattice, const Vec3& direction) {
  const double length = std::sqrt(dot(direction, direction));
  if (!(length > 0.0)) throw std::invalid_argument("zone_edge: zero direction");
  const Vec3 d = direction * (1.0 / length);
  const auto& a = lattice.primitive;
  const double volume = dot(a[0], cross(a[1], a[2]));
  const double scale = 2.0 * std::numbers::pi / volume;
  const std::array<Vec3, 3> b = {scale * cross(a[1], a[2]), scale * cross(a[2], a[0]),
                                 scale * cross(a[0], a[1])};
  // The zone is bounded by the bisecting planes of the shortest reciprocal vectors; for a
  // reduced primitive basis they are all among the combinations with coefficients in
  // -2..2.
  double edge = std::numeric_limits<double>::infinity();
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      for (int l = -2; l <= 2; ++l) {
        const Vec3 g = double(i) * b[0] + double(j) * b[1] + double(l) * b[2];
        const double along = dot(d, g);
        if (along > 1e-12 * std::sqrt(dot(g, g))) edge = std::min(edge, 0.5 * dot(g, g) / along);
      }
  return edge;
}

}  // namespace granwave
