#pragma once
// No tangential force (k_t = 0).
#include "granwave/contact/parts.hpp"

namespace granwave {

struct Frictionless {
  static constexpr int history_size = 0;
  static constexpr bool is_active = false;
  static constexpr std::string_view name = "frictionless";
  static constexpr std::array<LawKey, 0> keys{};
  // What contact.kt = 0 means (CoulombSpring's key: friction is switched on by its spring).
  static bool chosen_by(const LawParameters& p) { return !(p["kt"] > 0.0); }
  static Frictionless from(const LawParameters&) { return {}; }
  double tangent_stiffness() const { return 0.0; }

  TangentialResult force(const double*, const double*, double, double, History) const { return {}; }
};

}  // namespace granwave
