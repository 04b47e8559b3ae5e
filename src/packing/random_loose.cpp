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

// Removes the mass-weighted mean velocity of the mobile particles, summed in id order.
void remove_momentum(ParticleStore& p) {
  Vec3 momentum;
  double mass = 0.0;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    if (p.fixed[i]) continue;
    for (int d = 0; d < 3; ++d) momentum[d] += p.mass[i] * p.v[d][i];
    mass += p.mass[i];
  }
  if (mass == 0.0) return;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    if (!p.fixed[i])
      for (int d = 0; d < 3; ++d) p.v[d][i] -= momentum[d] / mass;
}

}  // namespace

Packing build_random_loose(const RandomLooseSpec& spec) {
  if (spec.nx < 1 || spec.ny < 1 || spec.layers < 2)
    throw std::invalid_argument("a loose lattice needs nx, ny >= 1 and at least 2 layers");
  const double largest = spec.radii.largest();
  const double s = spec.spacing > 0.0 ? spec.spacing : kLooseSpacingPerRadius * largest;
  if (!(s > 2.0 * largest))
    throw std::invalid_argument("the loose lattice spacing must exceed the largest diameter");
  RadiusSampler radii(spec.radii, spec.radius_seed);
  NormalDeviates velocities(velocity_stream_seed(spec.velocity_seed));
  const std::vector<bool> fixed = fixed_layer_flags(spec.layers, spec.fixed_layers);

  Packing out;
  out.n_layers = spec.layers;
  out.layer_spacing = s;
  out.box.lo = {0.0, 0.0, 0.0};
  out.box.hi = {spec.nx * s, spec.ny * s, spec.layers * s};
  out.box.periodic = spec.periodic;
  GlobalId id = 0;
  for (int l = 0; l < spec.layers; ++l) {
    out.layer_z.push_back((l + 0.5) * s);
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
        if (p.fixed) p.velocity = Vec3{};
        out.particles.add_local(p);
      }
  }
  remove_momentum(out.particles);
  return out;
}

}  // namespace granwave
