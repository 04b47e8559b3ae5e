#pragma once
// The loose start of the tablets of thesis 4.2: particles on the sites of a wide simple
// cubic lattice, none touching, radii from a RadiusDistribution and Gaussian random
// velocities of zero total momentum, free to fall into disorder under compression.
#include <array>
#include <cstdint>
#include <vector>

#include "granwave/packing/fcc_bar.hpp"
#include "granwave/packing/radius_distribution.hpp"

namespace granwave {

// A site's spacing with no explicit one: 2.2 times the largest possible radius, so the
// closest two surfaces start 0.2 radii apart.
inline constexpr double kLooseSpacingPerRadius = 2.2;

struct RandomLooseSpec {
  int nx = 4, ny = 4, layers = 6;  // sites along x, y and z (z: the layers)
  RadiusDistribution radii;
  std::uint64_t radius_seed = 1;
  double spacing = 0.0;       // between neighbouring sites; 0: kLooseSpacingPerRadius x largest
  double velocity_std = 0.0;  // [m/s] of each velocity component before the mean is removed
  std::uint64_t velocity_seed = 1;
  double density = 2000.0;
  std::array<bool, 3> periodic{true, true, false};
  std::vector<int> fixed_layers{0, -1};  // negative: counted from the last layer
};

// Site (i, j, l) at ((i + 1/2) s, (j + 1/2) s, (l + 1/2) s) in the box [0, n s) of each
// axis; its particle is in layer l, ids run layer by layer, x fastest (as the FCC bar's).
// Fixed particles stay at rest; the mobile ones get normal velocity components from
// velocity_seed, less their mass-weighted mean, so the total momentum is zero. Throws
// std::invalid_argument for fewer than 1 x 1 x 2 sites, a spacing at which the largest
// possible particles would touch, or an impossible radius distribution.
Packing build_random_loose(const RandomLooseSpec& spec);
// Layers [first_layer, end_layer) only, bit for bit as build_random_loose makes them: what
// one rank builds of a loose packing split along z. The one seeded stream is drawn through
// every site (cheap next to a time step) so that the radii, the velocities and the momentum
// removed from them do not depend on the split; only the slab's particles are stored.
Packing build_random_loose_layers(const RandomLooseSpec& spec, int first_layer, int end_layer);
// Box, layer heights and spacing of the loose packing, without its particles.
Packing random_loose_frame(const RandomLooseSpec& spec);

}  // namespace granwave
