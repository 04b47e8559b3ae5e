#include "granwave/simulation/random_loose_setup.hpp"

#include <sstream>
#include <stdexcept>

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

// Nearest-image pairs need a periodic length of at least twice the interaction range.
void check_periodic_lengths(const Input& input, const Box& box, double largest_radius) {
  const double skin = input.neighbor.skin.value_or(0.1 * input.packing.radius);
  const double range = 2.0 * largest_radius + skin;
  const char* count_key[3] = {"packing.nx", "packing.ny", "packing.layers"};
  for (int d = 0; d < 3; ++d) {
    if (!box.periodic[d] || box.length(d) >= 2.0 * range) continue;
    std::ostringstream msg;
    msg << "the periodic box along "
        << "xyz"[d] << " (" << box.length(d) << " m) is shorter than twice the interaction range ("
        << 2.0 * range << " m); use more particles along "
        << "xyz"[d] << " or a wider packing.lattice_spacing";
    throw input.error(count_key[d], msg.str());
  }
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

Packing build_random_loose_packing(const Input& input) {
  const RandomLooseSpec spec = random_loose_spec(input);
  Packing packing;
  try {
    packing = build_random_loose(spec);
  } catch (const std::invalid_argument& e) {
    // Reached only with inputs that skipped load_input's checks.
    throw input.error("packing.type", e.what());
  }
  check_periodic_lengths(input, packing.box, spec.radii.largest());
  return packing;
}

}  // namespace granwave
