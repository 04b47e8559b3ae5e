#pragma once
// One contact evaluated in its canonical orientation: "lo" is the particle with the lower
// global id, n points from hi to lo. Both owners of a pair call this with bitwise equal
// inputs and so get bitwise equal outputs and history.
#include <cmath>

#include "granwave/contact/parts.hpp"

namespace granwave {

struct PairInput {
  double d[3];  // r_lo - r_hi + periodic shift
  double radius_lo, radius_hi;
  double v_lo[3], v_hi[3];
  double w_lo[3], w_hi[3];
};

struct PairOutput {
  bool touching = false;
  double normal[3] = {0, 0, 0};           // unit, from hi to lo
  double force[3] = {0, 0, 0};            // on lo; hi gets the opposite
  double tangential[3] = {0, 0, 0};       // tangential part of force
  double lever_lo = 0.0, lever_hi = 0.0;  // corrected radii a' = a - delta/2
  double overlap = 0.0;
  double energy = 0.0;
  double stiffness = 0.0;
};

// Torque on the particle whose corrected radius is `lever`: -a' n x f_t, the same
// expression for both partners in the canonical frame.
inline void contact_torque(const PairOutput& c, double lever, double* torque) {
  const double* n = c.normal;
  const double* ft = c.tangential;
  torque[0] = -lever * (n[1] * ft[2] - n[2] * ft[1]);
  torque[1] = -lever * (n[2] * ft[0] - n[0] * ft[2]);
  torque[2] = -lever * (n[0] * ft[1] - n[1] * ft[0]);
}

template <class Law>
inline PairOutput evaluate_pair(const Law& law, const PairInput& in, double* history, double dt) {
  PairOutput out;
  const double dist2 = in.d[0] * in.d[0] + in.d[1] * in.d[1] + in.d[2] * in.d[2];
  const double reach = in.radius_lo + in.radius_hi;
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
  out.lever_lo = in.radius_lo - 0.5 * delta;
  out.lever_hi = in.radius_hi - 0.5 * delta;

  // Surface relative velocity: v_ij = v_lo - v_hi + a'_lo n x w_lo + a'_hi n x w_hi.
  double vrel[3];
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const double spin = out.lever_lo * in.w_lo[k2] + out.lever_hi * in.w_hi[k2];
    const double spin_other = out.lever_lo * in.w_lo[k1] + out.lever_hi * in.w_hi[k1];
    vrel[k] = (in.v_lo[k] - in.v_hi[k]) + (n[k1] * spin - n[k2] * spin_other);
  }
  const double vn = vrel[0] * n[0] + vrel[1] * n[1] + vrel[2] * n[2];
  const double reduced_radius = in.radius_lo * in.radius_hi / reach;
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
