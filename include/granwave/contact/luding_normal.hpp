#pragma once
// Luding's adhesive, elasto-plastic, hysteretic normal law (Granular Matter 10 (2008) 235)
// as settled in physics.md section 2. History: the maximum overlap delta_max.
// Friction sees the repulsive part f_hys + k_c delta (>= 0 on every branch), so that
// adhesion raises the Coulomb limit as in Luding 2008.
#include <algorithm>
#include <cmath>

#include "granwave/contact/parts.hpp"

namespace granwave {

struct LudingNormal {
  static constexpr int history_size = 1;
  static constexpr std::string_view name = "luding";
  // Their defaults are no valid law: an input choosing "luding" must give them.
  static constexpr std::array keys{
      LawKey{"k1", 0.0, "N/m", KeyRule::greater(0.0), KeyChecked::when_chosen,
             "first (plastic) loading stiffness"},
      LawKey{"k2", 0.0, "N/m", KeyRule::greater_than_key("k1"), KeyChecked::when_chosen,
             "maximal un/reloading stiffness"},
      LawKey{"kc", 0.0, "N/m", KeyRule::at_least(0.0), KeyChecked::when_chosen,
             "adhesion stiffness"},
      LawKey{"phi_f", 0.0, "", KeyRule::inside(0.0, 1.0), KeyChecked::when_chosen,
             "plastic overlap fraction"}};
  // Hysteretic: its stiffness depends on the contact's past, not on the overlap alone.
  static constexpr Linearisation linearisation = Linearisation::none;
  double k1 = 0.0;     // first (plastic) loading
  double k2 = 0.0;     // maximal un/reloading stiffness
  double kc = 0.0;     // adhesion
  double phi_f = 0.0;  // plastic overlap fraction
  double gamma_n = 0.0;

  static LudingNormal from(const LawParameters& p) {
    return {p["k1"], p["k2"], p["kc"], p["phi_f"], p["gamma_n"]};
  }
  // The stiffest branch, un/reloading at k2, sets the time step.
  double time_step_stiffness(double) const { return k2; }

  double plastic_limit(double reduced_radius) const {
    return k2 / (k2 - k1) * phi_f * 2.0 * reduced_radius;
  }
  double unloading_stiffness(double delta_max, double delta_p) const {
    return delta_max >= delta_p ? k2 : k1 + (k2 - k1) * delta_max / delta_p;
  }
  // delta_max for which the un/reloading branch passes through (delta, -kc delta).
  double delta_max_through_adhesive_limit(double delta, double delta_p) const {
    const double c = (k2 - k1) / delta_p;
    const double below =
        (c * delta + std::sqrt(c * c * delta * delta + 4.0 * c * (k1 + kc) * delta)) / (2.0 * c);
    return below < delta_p ? below : (k2 + kc) * delta / (k2 - k1);
  }

  NormalResult force(double delta, double delta_dot, double reduced_radius, History history) const {
    const double delta_p = plastic_limit(reduced_radius);
    double& delta_max = history[0];
    double k_star = unloading_stiffness(delta_max, delta_p);
    double delta_0 = (1.0 - k1 / k_star) * delta_max;
    double f_hys = k_star * (delta - delta_0);
    if (f_hys >= k1 * delta) {  // virgin loading
      delta_max = delta;
      f_hys = k1 * delta;
      k_star = unloading_stiffness(delta_max, delta_p);
      delta_0 = (1.0 - k1 / k_star) * delta_max;
    } else if (f_hys <= -kc * delta) {  // adhesive limit drags the branch along
      delta_max = delta_max_through_adhesive_limit(delta, delta_p);
      f_hys = -kc * delta;
      k_star = unloading_stiffness(delta_max, delta_p);
      delta_0 = (1.0 - k1 / k_star) * delta_max;
    }
    const double stretch = delta - delta_0;
    return {f_hys + gamma_n * delta_dot, std::max(0.0, f_hys + kc * delta),
            0.5 * k_star * stretch * stretch, k_star};
  }
};

}  // namespace granwave
