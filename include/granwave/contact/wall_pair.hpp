#pragma once
// A particle against a planar wall: the pair kernel's law with the wall as a partner of
// infinite radius (reduced radius a_i) that does not spin. n is the wall's normal (from
// the wall to the particle); the overlap is a_i minus the particle's height above the
// wall. The contact point lies on the wall plane, so the lever arm is a_i - delta where
// the law measures it from the contact point (a_i - delta/2 between two spheres) and a_i
// where it uses the full radius.
#include "granwave/contact/pair_kernel.hpp"

namespace granwave {

struct WallPairInput {
  int axis = 2;                // the wall's normal is +axis (a lower wall) or -axis (upper)
  double sign = 1.0;           // +1 lower wall, -1 upper wall
  double height = 0.0;         // sign * (r_axis - wall position): distance of the centre
  double wall_velocity = 0.0;  // along the axis
  double radius = 0.0;
  double v[3], w[3];
};

// Always a full evaluation (geometry, normal and tangential parts, and zeros with a
// forgotten history where the particle does not touch).
template <class Law>
inline PairOutput evaluate_wall_pair(const Law& law, const WallPairInput& in, History history,
                                     double dt) {
  const double delta = in.radius - in.height;
  const bool touching = delta > 0.0;
  double n[3] = {0.0, 0.0, 0.0};
  n[in.axis] = in.sign;
  const double lever = in.radius - 2.0 * law.lever_share * delta;
  double vrel[3] = {in.v[0], in.v[1], in.v[2]};
  vrel[in.axis] -= in.wall_velocity;
  if constexpr (Law::TangentialType::is_active) {
    // n x (a' w): the spin's surface velocity at the contact point.
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      vrel[k] += lever * (n[k1] * in.w[k2] - n[k2] * in.w[k1]);
    }
  }
  const double vn = vrel[0] * n[0] + vrel[1] * n[1] + vrel[2] * n[2];
  const PairGeometry g{touching,
                       {n[0], n[1], n[2]},
                       {vrel[0] - vn * n[0], vrel[1] - vn * n[1], vrel[2] - vn * n[2]},
                       lever,
                       0.0,
                       delta,
                       law.normal.force(delta, -vn, in.radius, history)};
  return finish_pair(law, g, history, dt);
}

}  // namespace granwave
