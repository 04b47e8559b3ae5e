#pragma once
// The named contact laws. Adding one is a line here (plus its parts' headers); the force
// pass is instantiated once per law and chosen once per pass with std::visit.
#include <variant>

#include "granwave/contact/coulomb_spring.hpp"
#include "granwave/contact/frictionless.hpp"
#include "granwave/contact/hertz_normal.hpp"
#include "granwave/contact/linear_normal.hpp"
#include "granwave/contact/luding_normal.hpp"
#include "granwave/contact/parts.hpp"

namespace granwave {

using LinearFrictionless = ContactLaw<LinearNormal, Frictionless>;
using LinearFrictional = ContactLaw<LinearNormal, CoulombSpring>;
using HertzFrictionless = ContactLaw<HertzNormal, Frictionless>;
using HertzFrictional = ContactLaw<HertzNormal, CoulombSpring>;
using LudingFrictionless = ContactLaw<LudingNormal, Frictionless>;
using LudingFrictional = ContactLaw<LudingNormal, CoulombSpring>;

using AnyContactLaw = std::variant<LinearFrictionless, LinearFrictional, HertzFrictionless,
                                   HertzFrictional, LudingFrictionless, LudingFrictional>;

inline int history_size(const AnyContactLaw& law) {
  return std::visit([](const auto& l) { return std::decay_t<decltype(l)>::history_size; }, law);
}

}  // namespace granwave
