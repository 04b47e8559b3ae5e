#include "granwave/analysis/stiffness_tensor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace granwave {

StiffnessTensor stiffness_tensor(std::span<const double> branch, std::span<const double> kn,
                                 std::span<const double> kt, double volume) {
  const std::vector<double> ones(kn.size(), 1.0);
  return stiffness_tensor(branch, kn, kt, ones, volume);
}

StiffnessTensor stiffness_tensor(std::span<const double> branch, std::span<const double> kn,
                                 std::span<const double> kt, std::span<const double> weights,
                                 double volume) {
  if (branch.size() != 3 * kn.size() || kt.size() != kn.size() || weights.size() != kn.size())
    throw std::invalid_argument("stiffness_tensor: arrays of different lengths");
  StiffnessTensor out;
  for (std::size_t k = 0; k < kn.size(); ++k) {
    if (weights[k] == 0.0) continue;
    const double* l = &branch[3 * k];
    const double l2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
    const double inv = 1.0 / std::sqrt(l2);
    const double n[3] = {l[0] * inv, l[1] * inv, l[2] * inv};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int e = 0; e < 3; ++e)
          for (int d = 0; d < 3; ++d) {
            const double projector = (b == d ? 1.0 : 0.0) - n[b] * n[d];
            out.c[((a * 3 + b) * 3 + e) * 3 + d] +=
                weights[k] * l2 *
                (kn[k] * n[a] * n[b] * n[e] * n[d] + kt[k] * n[a] * projector * n[e]) / volume;
          }
  }
  return out;
}

ElasticWaveSpeeds elastic_wave_speeds(const StiffnessTensor& c, double rho) {
  constexpr int x = 0, z = 2;
  return {std::sqrt(c(z, z, z, z) / rho), std::sqrt(c(z, x, z, x) / rho),
          std::sqrt(c(x, x, x, x) / rho), std::sqrt(c(x, z, x, z) / rho)};
}

BulkStiffness bulk_stiffness(std::span<const double> radius, std::span<const std::int32_t> layer,
                             std::span<const std::uint8_t> fixed,
                             std::span<const std::int64_t> pairs, std::span<const double> branch,
                             std::span<const double> kn, std::span<const double> kt,
                             double cross_section, double layer_spacing, double density) {
  const std::size_t n = radius.size();
  if (layer.size() != n || fixed.size() != n || pairs.size() != 2 * kn.size())
    throw std::invalid_argument("bulk_stiffness: arrays of different lengths");
  std::vector<double> weight(n);
  std::vector<char> mobile_layer;
  double solid = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    weight[i] = fixed[i] ? 0.0 : 1.0;
    const auto l = static_cast<std::size_t>(layer[i]);
    if (l >= mobile_layer.size()) mobile_layer.resize(l + 1, 0);
    if (!fixed[i]) mobile_layer[l] = 1;
    solid += weight[i] * 4.0 / 3.0 * std::numbers::pi * radius[i] * radius[i] * radius[i];
  }
  std::vector<double> contact_weight(kn.size());
  for (std::size_t k = 0; k < kn.size(); ++k)
    contact_weight[k] = 0.5 * (weight[static_cast<std::size_t>(pairs[2 * k])] +
                               weight[static_cast<std::size_t>(pairs[2 * k + 1])]);
  BulkStiffness out;
  out.volume = cross_section * layer_spacing *
               static_cast<double>(std::count(mobile_layer.begin(), mobile_layer.end(), 1));
  out.bulk_density = density * solid / out.volume;
  out.c = stiffness_tensor(branch, kn, kt, contact_weight, out.volume);
  out.speed = elastic_wave_speeds(out.c, out.bulk_density);
  return out;
}

}  // namespace granwave
