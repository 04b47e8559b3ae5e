#pragma once
// The FCC lattice as granwave's bars stack it (physics.md 4, docs/theory.md): square
// layers in x-y with in-plane spacing s, every second layer shifted by (s/2, s/2), layer
// spacing s/sqrt(2). z is a cubic <001> axis, x and y are <110> axes.
#include <array>

#include "granwave/lattice/bloch_matrix.hpp"

namespace granwave {

struct BravaisLattice {
  std::array<Vec3, 3> primitive;  // primitive translation vectors
  BondStar star;                  // contacts of one particle, one of each +-pair
};

// Contact (centre-to-centre) distance s = 2a - overlap.
BravaisLattice fcc_square_layers(double contact_distance);

// The same crystal turned as a bar along its x axis (packing.orientation = "x"): every
// vector (x, y, z) becomes (y, z, x), so the bar's z is the crystal's x.
BravaisLattice along_crystal_x(const BravaisLattice& lattice);

// Distance from k = 0 to the boundary of the first Brillouin zone along `direction`
// (any length) [rad/m]; pi / (s / sqrt 2) along z for fcc_square_layers.
double zone_edge(const BravaisLattice& lattice, const Vec3& direction);

}  // namespace granwave
