#pragma once
// No tangential force (k_t = 0).
#include "granwave/contact/parts.hpp"

namespace granwave {

struct Frictionless {
  static constexpr int history_size = 0;
  static constexpr bool is_active = false;

  TangentialResult force(const double*, const double*, double, double, History) const { return {}; }
};

}  // namespace granwave
