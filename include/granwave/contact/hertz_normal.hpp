#pragma once
// Hertz: f = k_H delta^(3/2) + gamma_n d(delta)/dt.
#include <algorithm>
#include <cmath>

#include "granwave/contact/parts.hpp"

namespace granwave {

struct HertzNormal {
  static constexpr int history_size = 0;
  static constexpr std::string_view name = "hertz";
  static constexpr std::array keys{LawKey{"kh", 4.5e7, "N/m^1.5", KeyRule::greater(0.0),
                                          KeyChecked::always, "Hertz constant k_H"}};
  static constexpr Linearisation linearisation = Linearisation::elastic;
  double kh = 0.0;
  double gamma_n = 0.0;

  static HertzNormal from(const LawParameters& p) { return {p["kh"], p["gamma_n"]}; }
  // The tangent stiffness at the typical overlap (none at a negative one).
  double time_step_stiffness(double overlap) const {
    return force(std::max(overlap, 0.0), 0.0, 1.0, History(nullptr)).stiffness;
  }

  NormalResult force(double delta, double delta_dot, double, History) const {
    const double root = std::sqrt(delta);
    const double elastic = kh * delta * root;
    return {elastic + gamma_n * delta_dot, elastic, 0.4 * elastic * delta, 1.5 * kh * root};
  }
};

}  // namespace granwave
