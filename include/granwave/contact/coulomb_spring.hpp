#pragma once
// Cundall-Strack tangential spring with static/dynamic Coulomb friction (physics.md 2,
// thesis eqs. 4.2-4.8). History: the spring xi (3) and the sliding flag.
#include <cmath>

#include "granwave/contact/parts.hpp"

namespace granwave {

struct CoulombSpring {
  static constexpr int history_size = 4;
  static constexpr bool is_active = true;
  static constexpr std::string_view name = "coulomb_spring";
  static constexpr std::array keys{
      LawKey{"kt", 0.0, "N/m", KeyRule::at_least(0.0), KeyChecked::always,
             "tangential spring k_t; 0 = frictionless"},
      LawKey{"gamma_t", 0.0, "kg/s", KeyRule::at_least(0.0), KeyChecked::always,
             "tangential dashpot"},
      LawKey{"mu_s", 0.5, "", KeyRule::at_least_key("mu_d"), KeyChecked::always,
             "static friction coefficient"},
      LawKey{"mu_d", 0.5, "", KeyRule::at_least(0.0), KeyChecked::always,
             "dynamic friction coefficient"}};
  double kt = 0.0;
  double gamma_t = 0.0;
  double mu_s = 0.5;
  double mu_d = 0.5;

  static bool chosen_by(const LawParameters& p) { return p["kt"] > 0.0; }
  static CoulombSpring from(const LawParameters& p) {
    return {p["kt"], p["gamma_t"], p["mu_s"], p["mu_d"]};
  }
  double tangent_stiffness() const { return kt; }

  TangentialResult force(const double* n, const double* vt, double f_coulomb, double dt,
                         History history) const {
    // Branch-free (parts.hpp): both outcomes are computed and one is selected.
    double xi[3] = {history[0], history[1], history[2]};
    const bool was_sliding = history[3] != 0.0;
    // The contact frame may have turned since the last step: bring the spring back into
    // the tangent plane, keeping its length, so that it stays objective.
    const double old_length2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
    const double xn = xi[0] * n[0] + xi[1] * n[1] + xi[2] * n[2];
    const double projected[3] = {xi[0] - xn * n[0], xi[1] - xn * n[1], xi[2] - xn * n[2]};
    const double projected_length2 =
        projected[0] * projected[0] + projected[1] * projected[1] + projected[2] * projected[2];
    const bool has_length = projected_length2 > 0.0;
    const double scale =
        has_length ? std::sqrt(old_length2 / (has_length ? projected_length2 : 1.0)) : 0.0;
    for (int d = 0; d < 3; ++d) xi[d] = projected[d] * scale;

    // The spring is first brought up to the current positions (xi += v_t dt with the
    // half-step velocity) and then tested. Testing the old spring instead makes the force
    // lag the motion by one step, which under velocity Verlet feeds energy into every
    // stuck contact (docs/theory.md).
    for (int d = 0; d < 3; ++d) xi[d] += vt[d] * dt;
    double test[3];
    for (int d = 0; d < 3; ++d) test[d] = -kt * xi[d] - gamma_t * vt[d];
    const double test2 = test[0] * test[0] + test[1] * test[1] + test[2] * test[2];
    const double normal = f_coulomb > 0.0 ? f_coulomb : 0.0;
    const double limit = (was_sliding ? mu_d : mu_s) * normal;
    // Compared squared, so that a sticking contact needs no square root of its own.
    const bool sticks = test2 <= limit * limit;
    // Sliding: at the dynamic limit, with the spring shortened to match it (eq. 4.7).
    const double dynamic = mu_d * normal;
    // Not waiting for the test: where the contact sticks this is discarded (and may be
    // 1/0 there, whose inf and NaN are never selected).
    const double inv_norm = 1.0 / std::sqrt(test2);
    const double inv_kt = kt > 0.0 ? 1.0 / kt : 0.0;
    double force[3];
    for (int d = 0; d < 3; ++d) {
      const double sliding_force = dynamic * (test[d] * inv_norm);
      force[d] = sticks ? test[d] : sliding_force;
      xi[d] = sticks ? xi[d] : -(sliding_force + gamma_t * vt[d]) * inv_kt;
      history[d] = xi[d];
    }
    history[3] = sticks ? 0.0 : 1.0;
    // Built whole, not field by field: a zero-initialised local then filled in is a
    // memset the vectoriser gives up on.
    return {{force[0], force[1], force[2]},
            0.5 * kt * (xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2])};
  }
};

}  // namespace granwave
