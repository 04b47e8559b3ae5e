#pragma once
// Linear spring-dashpot: f = k_n delta + gamma_n d(delta)/dt, no clamping.
#include "granwave/contact/parts.hpp"

namespace granwave {

struct LinearNormal {
  static constexpr int history_size = 0;
  static constexpr std::string_view name = "linear";
  static constexpr std::array keys{LawKey{"kn", 1.0e5, "N/m", KeyRule::greater(0.0),
                                          KeyChecked::always, "normal stiffness k_n"}};
  static constexpr Linearisation linearisation = Linearisation::constant;
  double kn = 0.0;
  double gamma_n = 0.0;

  static LinearNormal from(const LawParameters& p) { return {p["kn"], p["gamma_n"]}; }
  double time_step_stiffness(double) const { return kn; }

  NormalResult force(double delta, double delta_dot, double, History) const {
    const double elastic = kn * delta;
    return {elastic + gamma_n * delta_dot, elastic, 0.5 * kn * delta * delta, kn};
  }
};

}  // namespace granwave
