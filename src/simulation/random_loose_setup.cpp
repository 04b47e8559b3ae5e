#include "granwave/simulation/random_loose_setup.hpp"

#include <stdexcept>

#include "granwave/simulation/setup.hpp"

namespace granwave {
namespace {

RadiusDistribution radius_distribution(const PackingInput& p) {
  RadiusDistribution radii;
  radii.mean = p.radius;
  const PolydispersityInput& poly = p.polydispersity;
  if (!poly.enabled) return radii;
  if (poly.distribution == "gaussian") {
    radii.law = RadiusLaw::gaussian;
    radii.std_dev = poly.std_dev;
    radii.min_radius = poly.min_radius;
    radii.max_radius = poly.max_radius;
  } else {
    radii.law = RadiusLaw::uniform;
    radii.half_width = poly.half_width;
  }
  return radii;
}

}  // namespace

RandomLooseSpec random_loose_spec(const Input& input) {
  const PackingInput& p = input.packing;
  RandomLooseSpec spec;
  spec.nx = p.nx;
  spec.ny = p.ny;
  spec.layers = p.layers;
  spec.radii = radius_distribution(p);
  spec.radius_seed = p.polydispersity.seed;
  spec.spacing = p.lattice_spacing.value_or(0.0);
  spec.velocity_std = p.velocity_std;
  spec.velocity_seed = p.velocity_seed;
  spec.density = input.particles.density;
  spec.periodic = p.periodic;
  spec.fixed_layers = p.fixed_layers;
  return spec;
}

Packing build_random_loose_share(const Input& input, int rank, int ranks) {
  const RandomLooseSpec spec = random_loose_spec(input);
  Packing frame;
  try {
    frame = random_loose_frame(spec);
  } catch (const std::invalid_argument& e) {
    // Reached only with inputs that skipped load_input's checks.
    throw input.error("packing.type", e.what());
  }
  check_periodic_lengths(input, frame.box, spec.radii.largest(),
                         " or a wider packing.lattice_spacing");
  const Slab slab = layer_share(input, frame, rank, ranks);
  return build_random_loose_layers(spec, slab.first_layer, slab.end_layer);
}

}  // namespace granwave
