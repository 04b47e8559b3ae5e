#pragma once
// One contact seen from one of its particles ("self"); n points from the other particle
// to self. Each owner of a pair evaluates it from its own side. The two views are exact
// negatives of each other (negation and the two-term sums involved are exact in IEEE
// arithmetic), so the forces are equal and opposite to the bit and both copies of the
// history stay consistent; and since every input is an exact copy, the result does not
// depend on where the partner lives.
#include <cmath>

#include "granwave/contact/parts.hpp"

namespace granwave {

struct PairInput {
  double d[3];  // r_self - r_other + periodic shift
  double radius_self, radius_other;
  double v_self[3], v_other[3];
  double w_self[3], w_other[3];
};

struct PairOutput {
  bool touching = false;
  double normal[3] = {0, 0, 0};                // unit, from other to self
  double force[3] = {0, 0, 0};                 // on self; the other gets the opposite
  double tangential[3] = {0, 0, 0};            // tangential part of force
  double lever_self = 0.0, lever_other = 0.0;  // corrected radii a' = a - delta/2
  double overlap = 0.0;
  double energy = 0.0;
  double stiffness = 0.0;
};

// Torque on the particle whose corrected radius is `lever`: -a' n x f_t, the same
// expression for both partners in self's frame.
inline void contact_torque(const PairOutput& c, double lever, double* torque) {
  const double* n = c.normal;
  const double* ft = c.tangential;
  torque[0] = -lever * (n[1] * ft[2] - n[2] * ft[1]);
  torque[1] = -lever * (n[2] * ft[0] - n[0] * ft[2]);
  torque[2] = -lever * (n[0] * ft[1] - n[1] * ft[0]);
}

// Always inlined: returned through memory, the output struct costs more than the math.
template <class Law>
[[gnu::always_inline]] inline PairOutput evaluate_pair(const Law& law, const PairInput& in,
                                                       double* history, double dt) {
  PairOutput out;
  const double dist2 = in.d[0] * in.d[0] + in.d[1] * in.d[1] + in.d[2] * in.d[2];
  const double reach = in.radius_self + in.radius_other;
  if (dist2 >= reach * reach) {
    for (int k = 0; k < Law::history_size; ++k) history[k] = 0.0;  // an open contact forgets
    return out;
  }
  const double dist = std::sqrt(dist2);
  const double inv_dist = 1.0 / dist;
  const double delta = reach - dist;
  double* n = out.normal;
  for (int k = 0; k < 3; ++k) n[k] = in.d[k] * inv_dist;
  out.touching = true;
  out.overlap = delta;
  out.lever_self = in.radius_self - 0.5 * delta;
  out.lever_other = in.radius_other - 0.5 * delta;

  // Surface relative velocity v_ij = v_self - v_other + n x (a'_self w_self + a'_other w_other);
  // spins do not change its normal part, so frictionless laws skip them.
  double vrel[3];
  for (int k = 0; k < 3; ++k) vrel[k] = in.v_self[k] - in.v_other[k];
  if constexpr (Law::TangentialType::is_active) {
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      const double spin = out.lever_self * in.w_self[k2] + out.lever_other * in.w_other[k2];
      const double spin_other = out.lever_self * in.w_self[k1] + out.lever_other * in.w_other[k1];
      vrel[k] += n[k1] * spin - n[k2] * spin_other;
    }
  }
  const double vn = vrel[0] * n[0] + vrel[1] * n[1] + vrel[2] * n[2];
  const double reduced_radius = in.radius_self * in.radius_other / reach;
  const NormalResult normal = law.normal.force(delta, -vn, reduced_radius, history);
  out.energy = normal.energy;
  out.stiffness = normal.stiffness;
  for (int k = 0; k < 3; ++k) out.force[k] = normal.force * n[k];

  if constexpr (Law::TangentialType::is_active) {
    double vt[3];
    for (int k = 0; k < 3; ++k) vt[k] = vrel[k] - vn * n[k];
    const TangentialResult t =
        law.tangential.force(n, vt, normal.coulomb, dt, history + Law::tangential_offset);
    out.energy += t.energy;
    for (int k = 0; k < 3; ++k) {
      out.tangential[k] = t.force[k];
      out.force[k] += t.force[k];
    }
  }
  return out;
}

}  // namespace granwave
