#pragma once
// The long FCC bar of thesis 3.3 / 4.1.2: square x-y layers of nx x ny particles with
// in-plane spacing s = 2a - delta, every second layer shifted by (s/2, s/2), layer spacing
// s/sqrt(2), so that all 12 contacts of a particle have the same overlap delta.
// Built with CrystalAxis::x, the same crystal is turned so that its x axis (a <110> axis)
// runs along the bar (see build_fcc_bar).
#include <array>
#include <cstdint>
#include <vector>

#include "granwave/core/particles.hpp"
#include "granwave/domain/box.hpp"

namespace granwave {

// The axis of the reference crystal (square layers in x-y stacked along z) that runs
// along the bar's z.
enum class CrystalAxis { z, x };

struct FccBarSpec {
  CrystalAxis axis = CrystalAxis::z;
  int nx = 4, ny = 4, layers = 200;
  double radius = 1.0e-3;
  double overlap = 1.0e-6;
  double density = 2000.0;
  std::array<bool, 3> periodic{true, true, false};
  std::vector<int> fixed_layers{0, -1};  // negative: counted from the last layer
  // Weak polydispersity: radii uniform in [radius - half_width, radius + half_width].
  double radius_half_width = 0.0;
  std::uint64_t seed = 1;
};

struct Packing {
  ParticleStore particles;
  Box box;
  int n_layers = 0;
  double layer_spacing = 0.0;
  std::vector<double> layer_z;  // nominal z of each layer
};

// Throws std::invalid_argument for impossible geometry (e.g. odd layer count with
// periodic z, which breaks the ABAB stacking across the boundary).
// CrystalAxis::x: the crystal turned by the cyclic rotation (x, y, z) -> (z, x, y), so
// the bar's x, y, z are the crystal's y, z, x. Layers are the crystal planes normal to x,
// s/2 apart; each is a rectangular nx x ny grid, s along x and sqrt(2) s along y, every
// second layer shifted by (s/2, s/sqrt 2). A particle touches 2 particles in its own
// layer, 4 in each neighbouring layer and 1 in each layer two away.
Packing build_fcc_bar(const FccBarSpec& spec);
// Layers [first_layer, end_layer) only, exactly as build_fcc_bar makes them (ids, radii,
// positions): what one rank builds of a bar split along z.
Packing build_fcc_bar_layers(const FccBarSpec& spec, int first_layer, int end_layer);
// Box, layer heights and spacing of the bar, without its particles.
Packing fcc_bar_frame(const FccBarSpec& spec);

// Uniform double in [0, 1) from a 64-bit engine, the same on every platform.
double uniform_unit(std::uint64_t bits);

}  // namespace granwave
