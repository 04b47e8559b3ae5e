#pragma once
// Hertz: f = k_H delta^(3/2) + gamma_n d(delta)/dt.
#include <cmath>

#include "granwave/contact/parts.hpp"

namespace granwave {

struct HertzNormal {
  static constexpr int history_size = 0;
  double kh = 0.0;
  double gamma_n = 0.0;

  NormalResult force(double delta, double delta_dot, double, History) const {
    const double root = std::sqrt(delta);
    const double elastic = kh * delta * root;
    return {elastic + gamma_n * delta_dot, elastic, 0.4 * elastic * delta, 1.5 * kh * root};
  }
};

}  // namespace granwave
