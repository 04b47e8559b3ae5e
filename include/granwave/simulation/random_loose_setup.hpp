#pragma once
// The input's packing.type = "random_loose": the spec of the loose cubic lattice and the
// lattice built and checked against the interaction range.
#include "granwave/config/input.hpp"
#include "granwave/packing/random_loose.hpp"

namespace granwave {

// The lattice, radii and velocities the validated input asks for.
RandomLooseSpec random_loose_spec(const Input& input);

// The layers of rank `rank`'s slab (of `ranks`), built from random_loose_spec; throws
// InputError naming packing.nx, packing.ny or packing.layers when a periodic side is
// shorter than twice the interaction range or there are more ranks than layers.
Packing build_random_loose_share(const Input& input, int rank, int ranks);

}  // namespace granwave
