#pragma once
// The simulation box and periodic images as plain arithmetic.
#include <array>
#include <cmath>

#include "granwave/core/vec3.hpp"

namespace granwave {

struct Box {
  Vec3 lo, hi;
  std::array<bool, 3> periodic{false, false, false};

  double length(int d) const { return hi[d] - lo[d]; }

  // Offset to add to d_raw = r_i - r_j so that the pair uses its nearest image: whole
  // multiples of the box length, and the negative of the offset j sees (nearbyint is odd;
  // both use +0.0 for no image), so both partners of a pair see the same geometry.
  Vec3 minimum_image_shift(const Vec3& d_raw) const {
    Vec3 s;
    for (int d = 0; d < 3; ++d)
      if (periodic[d]) {
        const double images = std::nearbyint(d_raw[d] / length(d));
        // +0.0 for "no image" whatever the sign of d_raw, so the stored offsets do not
        // depend on where a particle stood at the last rebuild.
        s[d] = images == 0.0 ? 0.0 : -length(d) * images;
      }
    return s;
  }

  // Position folded into [lo, hi) along periodic dimensions (for binning only).
  double wrap(int d, double x) const {
    if (!periodic[d]) return x;
    const double l = length(d);
    double y = x - l * std::floor((x - lo[d]) / l);
    if (y >= hi[d]) y -= l;  // floor rounding at the upper edge
    return y;
  }
};

}  // namespace granwave
