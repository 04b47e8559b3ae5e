#pragma once
// Linear spring-dashpot: f = k_n delta + gamma_n d(delta)/dt, no clamping.
#include "granwave/contact/parts.hpp"

namespace granwave {

struct LinearNormal {
  static constexpr int history_size = 0;
  double kn = 0.0;
  double gamma_n = 0.0;

  NormalResult force(double delta, double delta_dot, double, History) const {
    const double elastic = kn * delta;
    return {elastic + gamma_n * delta_dot, elastic, 0.5 * kn * delta * delta, kn};
  }
};

}  // namespace granwave
