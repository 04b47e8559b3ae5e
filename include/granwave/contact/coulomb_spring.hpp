#pragma once
// Cundall-Strack tangential spring with static/dynamic Coulomb friction (physics.md 2,
// thesis eqs. 4.2-4.8). History: the spring xi (3) and the sliding flag.
#include <cmath>

#include "granwave/contact/parts.hpp"

namespace granwave {

struct CoulombSpring {
  static constexpr int history_size = 4;
  static constexpr bool is_active = true;
  double kt = 0.0;
  double gamma_t = 0.0;
  double mu_s = 0.5;
  double mu_d = 0.5;

  TangentialResult force(const double* n, const double* vt, double f_coulomb, double dt,
                         double* history) const {
    double* xi = history;
    double& sliding = history[3];
    // The contact frame may have turned since the last step: bring the spring back into
    // the tangent plane, keeping its length, so that it stays objective.
    const double old_length2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
    const double xn = xi[0] * n[0] + xi[1] * n[1] + xi[2] * n[2];
    double projected[3] = {xi[0] - xn * n[0], xi[1] - xn * n[1], xi[2] - xn * n[2]};
    const double projected_length2 =
        projected[0] * projected[0] + projected[1] * projected[1] + projected[2] * projected[2];
    const double scale = projected_length2 > 0.0 ? std::sqrt(old_length2 / projected_length2) : 0.0;
    for (int d = 0; d < 3; ++d) xi[d] = projected[d] * scale;

    // The spring is first brought up to the current positions (xi += v_t dt with the
    // half-step velocity) and then tested. Testing the old spring instead makes the force
    // lag the motion by one step, which under velocity Verlet feeds energy into every
    // stuck contact (docs/theory.md).
    for (int d = 0; d < 3; ++d) xi[d] += vt[d] * dt;
    TangentialResult out;
    double test[3];
    for (int d = 0; d < 3; ++d) test[d] = -kt * xi[d] - gamma_t * vt[d];
    const double test2 = test[0] * test[0] + test[1] * test[1] + test[2] * test[2];
    const double normal = f_coulomb > 0.0 ? f_coulomb : 0.0;
    const double limit = (sliding != 0.0 ? mu_d : mu_s) * normal;
    // Compared squared: a sticking contact (the common case) needs no square root.
    if (test2 <= limit * limit) {
      sliding = 0.0;
      for (int d = 0; d < 3; ++d) out.force[d] = test[d];
    } else {
      // Slide at the dynamic limit and shorten the spring to match it (eq. 4.7).
      sliding = 1.0;
      const double dynamic = mu_d * normal;
      const double inv_norm = 1.0 / std::sqrt(test2);
      const double inv_kt = kt > 0.0 ? 1.0 / kt : 0.0;
      for (int d = 0; d < 3; ++d) {
        const double direction = test[d] * inv_norm;
        out.force[d] = dynamic * direction;
        xi[d] = -(dynamic * direction + gamma_t * vt[d]) * inv_kt;
      }
    }
    out.energy = 0.5 * kt * (xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
    return out;
  }
};

}  // namespace granwave
