#include "granwave/sources/sources.hpp"

#include <cmath>
#include <numbers>

namespace granwave {

std::size_t apply_velocity_pulse(ParticleStore& p, int layer, const Vec3& velocity,
                                 const Vec3& angular_velocity) {
  std::size_t excited = 0;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    if (p.layer[i] != layer || p.fixed[i]) continue;
    for (int d = 0; d < 3; ++d) {
      p.v[d][i] = velocity[d];
      p.w[d][i] = angular_velocity[d];
    }
    ++excited;
  }
  return excited;
}

std::size_t apply_layer_shift(ParticleStore& p, int layer, const Vec3& displacement) {
  std::size_t moved = 0;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    if (p.layer[i] != layer) continue;
    for (int d = 0; d < 3; ++d) p.r[d][i] += displacement[d];
    ++moved;
  }
  return moved;
}

void apply_standing_wave(ParticleStore& p, const std::vector<double>& layer_z, double z_origin,
                         double length, const std::vector<int>& modes, double amplitude) {
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    if (p.fixed[i]) continue;
    const double z = layer_z[p.layer[i]] - z_origin;
    double v = 0.0;
    for (int kappa : modes) v += amplitude * std::sin(2.0 * std::numbers::pi * kappa * z / length);
    p.v[2][i] = v;
  }
}

}  // namespace granwave
