#pragma once
// A head-on or oblique two-sphere system integrated with velocity Verlet directly on the
// pair kernel, for contact-level tests.
#include <cmath>
#include <numbers>
#include <vector>

#include "granwave/contact/pair_kernel.hpp"

namespace granwave::test {

struct Body {
  double r[3] = {0, 0, 0}, v[3] = {0, 0, 0}, w[3] = {0, 0, 0};
  double radius = 1e-3, mass = 0, inertia = 0;
};

inline Body sphere(double radius, double density) {
  Body b;
  b.radius = radius;
  b.mass = density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  b.inertia = 0.4 * b.mass * radius * radius;
  return b;
}

inline PairInput pair_input(const Body& lo, const Body& hi) {
  PairInput in{};
  for (int d = 0; d < 3; ++d) {
    in.d[d] = lo.r[d] - hi.r[d];
    in.v_self[d] = lo.v[d];
    in.v_other[d] = hi.v[d];
    in.w_self[d] = lo.w[d];
    in.w_other[d] = hi.w[d];
  }
  in.radius_self = lo.radius;
  in.radius_other = hi.radius;
  return in;
}

// Applies the pair's force and torques to both bodies over dt/2 (a Verlet kick).
inline void kick(Body& lo, Body& hi, const PairOutput& c, double half_dt) {
  double t_lo[3], t_hi[3];
  contact_torque(c, c.lever_self, t_lo);
  contact_torque(c, c.lever_other, t_hi);
  for (int d = 0; d < 3; ++d) {
    lo.v[d] += half_dt * c.force[d] / lo.mass;
    hi.v[d] -= half_dt * c.force[d] / hi.mass;
    lo.w[d] += half_dt * t_lo[d] / lo.inertia;
    hi.w[d] += half_dt * t_hi[d] / hi.inertia;
  }
}

inline void drift(Body& b, double dt) {
  for (int d = 0; d < 3; ++d) b.r[d] += dt * b.v[d];
}

}  // namespace granwave::test
