#pragma once
// One contact seen from one of its particles ("self"); n points from the other particle
// to self. The force pass evaluates every pair once per rank, in canonical orientation
// (self is the lower global id, integrate/pair_plan.hpp), and gives the other particle the
// exact negative of the force; a pair whose partner is a ghost is evaluated on both ranks
// from bitwise equal inputs (every input is an exact copy), so the result and the one
// history the pair has do not depend on where the partner lives.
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
  double lever_self = 0.0, lever_other = 0.0;  // torque arms (a - delta/2 or a: LeverArm)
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

// What the tangential stage of a pair needs from the normal stage: the contact frame,
// the tangential relative velocity and the normal force. The force pass keeps it in
// columns between its two loops (evaluate_items.hpp).
struct PairGeometry {
  bool touching;
  double normal[3];  // unit, from other to self
  double vt[3];      // tangential part of the surface relative velocity
  double lever_self, lever_other, overlap;
  NormalResult normal_force;
};

// Stage 1 of evaluate_pair: geometry, relative velocity and the normal part.
// Always inlined: returned through memory, the structs cost more than the math.
// Without branches: an open pair is evaluated like a touching one and its results are
// replaced by zeros at the end (its history too: an open contact forgets), so that a
// loop over pairs vectorises. Touching pairs get exactly the values of the plain code.
template <class Law>
[[gnu::always_inline]] inline PairGeometry pair_geometry(const Law& law, const PairInput& in,
                                                         History history) {
  const double dist2 = in.d[0] * in.d[0] + in.d[1] * in.d[1] + in.d[2] * in.d[2];
  const double reach = in.radius_self + in.radius_other;
  const bool touching = dist2 < reach * reach;
  const double dist = std::sqrt(dist2);
  const double inv_dist = 1.0 / dist;
  const double delta = reach - dist;
  double n[3];
  for (int k = 0; k < 3; ++k) n[k] = in.d[k] * inv_dist;
  const double lever_self = in.radius_self - law.lever_share * delta;
  const double lever_other = in.radius_other - law.lever_share * delta;

  // Surface relative velocity v_ij = v_self - v_other + n x (a'_self w_self + a'_other w_other);
  // spins do not change its normal part, so frictionless laws skip them.
  double vrel[3];
  for (int k = 0; k < 3; ++k) vrel[k] = in.v_self[k] - in.v_other[k];
  if constexpr (Law::TangentialType::is_active) {
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      const double spin = lever_self * in.w_self[k2] + lever_other * in.w_other[k2];
      const double spin_other = lever_self * in.w_self[k1] + lever_other * in.w_other[k1];
      vrel[k] += n[k1] * spin - n[k2] * spin_other;
    }
  }
  const double vn = vrel[0] * n[0] + vrel[1] * n[1] + vrel[2] * n[2];
  const double reduced_radius = in.radius_self * in.radius_other / reach;
  // Built whole, not field by field: a default-initialised local then filled in is a
  // memset the vectoriser gives up on.
  return {touching,
          {n[0], n[1], n[2]},
          {vrel[0] - vn * n[0], vrel[1] - vn * n[1], vrel[2] - vn * n[2]},
          lever_self,
          lever_other,
          delta,
          law.normal.force(delta, -vn, reduced_radius, history)};
}

// Stage 2 of evaluate_pair: the tangential part, and zeros for an open pair.
template <class Law>
[[gnu::always_inline]] inline PairOutput finish_pair(const Law& law, PairGeometry g,
                                                     History history, double dt) {
  const double* n = g.normal;
  double energy = g.normal_force.energy;
  double force[3], tangential[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < 3; ++k) force[k] = g.normal_force.force * n[k];

  if constexpr (Law::TangentialType::is_active) {
    const History tangential_history{&history[Law::tangential_offset], history.stride};
    const TangentialResult t =
        law.tangential.force(n, g.vt, g.normal_force.coulomb, dt, tangential_history);
    energy += t.energy;
    for (int k = 0; k < 3; ++k) {
      tangential[k] = t.force[k];
      force[k] += t.force[k];
    }
  }

  const bool touching = g.touching;
  for (int k = 0; k < Law::history_size; ++k) history[k] = touching ? history[k] : 0.0;
  // Built whole, not field by field: a zero-initialised local then filled in is a memset
  // the vectoriser gives up on.
  const auto open_is_zero = [touching](double x) { return touching ? x : 0.0; };
  return {touching,
          {open_is_zero(n[0]), open_is_zero(n[1]), open_is_zero(n[2])},
          {open_is_zero(force[0]), open_is_zero(force[1]), open_is_zero(force[2])},
          {open_is_zero(tangential[0]), open_is_zero(tangential[1]), open_is_zero(tangential[2])},
          open_is_zero(g.lever_self),
          open_is_zero(g.lever_other),
          open_is_zero(g.overlap),
          open_is_zero(energy),
          open_is_zero(g.normal_force.stiffness)};
}

template <class Law>
[[gnu::always_inline]] inline PairOutput evaluate_pair(const Law& law, const PairInput& in,
                                                       History history, double dt) {
  const PairGeometry g = pair_geometry(law, in, history);
  return finish_pair(law, g, history, dt);
}

}  // namespace granwave
