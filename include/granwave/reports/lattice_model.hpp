#pragma once
// The Bloch problem of an input file: the FCC lattice that `run` would build for it,
// linearised about rest (radius, overlap, density, k_n or k_H, k_t).
#include "granwave/config/input.hpp"
#include "granwave/lattice/fcc_lattice.hpp"

namespace granwave {

// Throws InputError for inputs the lattice theory does not describe (packing.type other
// than "fcc", contact.normal "luding", no overlap). `preload`: include the geometric
// stiffness of the contact forces at rest (BlochParameters::preload).
BlochParameters lattice_parameters(const Input& in, bool preload = false);

// The input's crystal in the bar's frame: fcc_square_layers of the contact distance,
// turned by along_crystal_x for packing.orientation = "x".
BravaisLattice lattice_of(const Input& in);

// Centre-to-centre distance of touching neighbours, s = 2a - overlap [m].
double lattice_contact_distance(const Input& in);

}  // namespace granwave
