#include "granwave/packing/fcc_bar.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

namespace granwave {

double uniform_unit(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

Packing build_fcc_bar(const FccBarSpec& spec) {
  if (spec.nx < 1 || spec.ny < 1 || spec.layers < 2)
    throw std::invalid_argument("FCC bar needs nx, ny >= 1 and at least 2 layers");
  if (spec.periodic[2] && spec.layers % 2 != 0)
    throw std::invalid_argument("periodic z needs an even number of layers");
  const double s = 2.0 * spec.radius - spec.overlap;
  const double spacing = s / std::sqrt(2.0);

  Packing out;
  out.n_layers = spec.layers;
  out.layer_spacing = spacing;
  out.box.lo = {0.0, 0.0, 0.0};
  out.box.hi = {spec.nx * s, spec.ny * s, spec.layers * spacing};
  out.box.periodic = spec.periodic;

  std::vector<bool> fixed(spec.layers, false);
  for (int l : spec.fixed_layers) {
    const int layer = l < 0 ? spec.layers + l : l;
    if (layer < 0 || layer >= spec.layers)
      throw std::invalid_argument("fixed layer index out of range");
    fixed[layer] = true;
  }

  std::mt19937_64 rng(spec.seed);
  GlobalId id = 0;
  for (int l = 0; l < spec.layers; ++l) {
    const double z = (l + 0.5) * spacing;
    out.layer_z.push_back(z);
    const double offset = (l % 2 == 0) ? 0.25 : 0.75;
    for (int j = 0; j < spec.ny; ++j)
      for (int i = 0; i < spec.nx; ++i) {
        ParticleSpec p;
        p.id = id++;
        p.layer = l;
        p.fixed = fixed[l];
        p.radius = spec.radius;
        if (spec.radius_half_width > 0.0)
          p.radius += spec.radius_half_width * (2.0 * uniform_unit(rng()) - 1.0);
        p.density = spec.density;
        p.position = {(i + offset) * s, (j + offset) * s, z};
        out.particles.add_local(p);
      }
  }
  return out;
}

}  // namespace granwave
