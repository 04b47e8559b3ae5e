#include "granwave/packing/fcc_bar.hpp"

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>

#include "granwave/packing/fixed_layers.hpp"

namespace granwave {

double uniform_unit(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

namespace {

// The in-layer cell and layer spacing of each orientation (see build_fcc_bar).
struct LayerGeometry {
  double spacing;              // between layers, along the bar
  std::array<double, 2> cell;  // in-layer period along x, y
  // Position in the layer of grid point (i, j) of layer l.
  std::array<double, 2> at(CrystalAxis axis, int l, int i, int j) const {
    const double offset = (l % 2 == 0) ? 0.25 : 0.75;
    if (axis == CrystalAxis::z) return {(i + offset) * cell[0], (j + offset) * cell[1]};
    return {(i + offset) * cell[0], (j + 0.25 + 0.5 * (l % 2)) * cell[1]};
  }
};

LayerGeometry layer_geometry(CrystalAxis axis, double s) {
  if (axis == CrystalAxis::z) return {s / std::sqrt(2.0), {s, s}};
  return {0.5 * s, {s, std::sqrt(2.0) * s}};
}

}  // namespace

Packing fcc_bar_frame(const FccBarSpec& spec) {
  if (spec.nx < 1 || spec.ny < 1 || spec.layers < 2)
    throw std::invalid_argument("FCC bar needs nx, ny >= 1 and at least 2 layers");
  if (spec.periodic[2] && spec.layers % 2 != 0)
    throw std::invalid_argument("periodic z needs an even number of layers");
  const double s = 2.0 * spec.radius - spec.overlap;
  const LayerGeometry geometry = layer_geometry(spec.axis, s);
  Packing out;
  out.n_layers = spec.layers;
  out.layer_spacing = geometry.spacing;
  out.box.lo = {0.0, 0.0, 0.0};
  out.box.hi = {spec.nx * geometry.cell[0], spec.ny * geometry.cell[1],
                spec.layers * geometry.spacing};
  out.box.periodic = spec.periodic;
  for (int l = 0; l < spec.layers; ++l) out.layer_z.push_back((l + 0.5) * geometry.spacing);
  return out;
}

Packing build_fcc_bar(const FccBarSpec& spec) { return build_fcc_bar_layers(spec, 0, spec.layers); }

Packing build_fcc_bar_layers(const FccBarSpec& spec, int first_layer, int end_layer) {
  Packing out = fcc_bar_frame(spec);
  if (first_layer < 0 || end_layer > spec.layers || first_layer > end_layer)
    throw std::invalid_argument("FCC bar: layer range outside the bar");
  const LayerGeometry geometry = layer_geometry(spec.axis, 2.0 * spec.radius - spec.overlap);
  const std::vector<bool> fixed = fixed_layer_flags(spec.layers, spec.fixed_layers);
  const std::int64_t per_layer = std::int64_t{spec.nx} * spec.ny;

  // One radius draw per particle in id order: skipping the draws of the layers below
  // makes a slab's radii those of the whole bar, whoever builds it.
  std::mt19937_64 rng(spec.seed);
  const bool polydisperse = spec.radius_half_width > 0.0;
  if (polydisperse) rng.discard(static_cast<unsigned long long>(first_layer * per_layer));
  GlobalId id = first_layer * per_layer;
  for (int l = first_layer; l < end_layer; ++l) {
    const double z = out.layer_z[l];
    for (int j = 0; j < spec.ny; ++j)
      for (int i = 0; i < spec.nx; ++i) {
        ParticleSpec p;
        p.id = id++;
        p.layer = l;
        p.fixed = fixed[l];
        p.radius = spec.radius;
        if (polydisperse) p.radius += spec.radius_half_width * (2.0 * uniform_unit(rng()) - 1.0);
        p.density = spec.density;
        const std::array<double, 2> xy = geometry.at(spec.axis, l, i, j);
        p.position = {xy[0], xy[1], z};
        out.particles.add_local(p);
      }
  }
  return out;
}

}  // namespace granwave
