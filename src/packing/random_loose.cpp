#include "granwave/packing/random_loose.hpp"

#include <stdexcept>

#include "granwave/packing/fixed_layers.hpp"

namespace granwave {
namespace {

// The velocities' engine seed from the input's seed: one splitmix64 step, so that equal
// radius and velocity seeds still give unrelated streams.
std::uint64_t velocity_stream_seed(std::uint64_t seed) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

Packing random_loose_frame(const RandomLooseSpec& spec) {
  if (spec.nx < 1 || spec.ny < 1 || spec.layers < 2)
    throw std::invalid_argument("a loose lattice needs nx, ny >= 1 and at least 2 layers");
  const double largest = spec.radii.largest();
  const double s = spec.spacing > 0.0 ? spec.spacing : kLooseSpacingPerRadius * largest;
  if (!(s > 2.0 * largest))
    throw std::invalid_argument("the loose lattice spacing must exceed the largest diameter");
  Packing out;
  out.n_layers = spec.layers;
  out.layer_spacing = s;
  out.box.lo = {0.0, 0.0, 0.0};
  out.box.hi = {spec.nx * s, spec.ny * s, spec.layers * s};
  out.box.periodic = spec.periodic;
  for (int l = 0; l < spec.layers; ++l) out.layer_z.push_back((l + 0.5) * s);
  return out;
}

Packing build_random_loose_layers(const RandomLooseSpec& spec, int first_layer, int end_layer) {
  Packing out = random_loose_frame(spec);
  if (first_layer < 0 || end_layer > spec.layers || first_layer > end_layer)
    throw std::invalid_argument("the layers to build lie outside the loose lattice");
  const double s = out.layer_spacing;
  RadiusSampler radii(spec.radii, spec.radius_seed);
  NormalDeviates velocities(velocity_stream_seed(spec.velocity_seed));
  const std::vector<bool> fixed = fixed_layer_flags(spec.layers, spec.fixed_layers);
  // The mass-weighted mean velocity of all mobile particles, summed in id order over the
  // whole lattice whatever the slab, so every split removes the same bits.
  Vec3 momentum;
  double mobile_mass = 0.0;
  GlobalId id = 0;
  for (int l = 0; l < spec.layers; ++l)
    for (int j = 0; j < spec.ny; ++j)
      for (int i = 0; i < spec.nx; ++i) {
        ParticleSpec p;
        p.id = id++;
        p.layer = l;
        p.fixed = fixed[l];
        p.radius = radii.next();
        p.density = spec.density;
        p.position = {(i + 0.5) * s, (j + 0.5) * s, (l + 0.5) * s};
        // Drawn for fixed particles too, so fixed_layers leaves the others' draws alone.
        for (int d = 0; d < 3; ++d) p.velocity[d] = spec.velocity_std * velocities.next();
        if (p.fixed) {
          p.velocity = Vec3{};
        } else {
          const double m = sphere_mass(p.density, p.radius);
          for (int d = 0; d < 3; ++d) momentum[d] += m * p.velocity[d];
          mobile_mass += m;
        }
        if (l >= first_layer && l < end_layer) out.particles.add_local(p);
      }
  if (mobile_mass == 0.0) return out;
  ParticleStore& p = out.particles;
  for (std::size_t k = 0; k < p.n_local(); ++k)
    if (!p.fixed[k])
      for (int d = 0; d < 3; ++d) p.v[d][k] -= momentum[d] / mobile_mass;
  return out;
}

Packing build_random_loose(const RandomLooseSpec& spec) {
  return build_random_loose_layers(spec, 0, spec.layers);
}

}  // namespace granwave
