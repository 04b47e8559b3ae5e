#pragma once
// The contact-law registry: every normal and every tangential part an input can choose.
// Adding a law is its part header plus its name in one of the two lists below (see
// docs/adding-a-contact-law.md); the named laws are all the pairs (normal, tangential),
// composed at compile time. The force pass is instantiated once per law and chosen once
// per pass with std::visit. What the rest of granwave asks of the registry at run time
// (names, keys, factory, stiffness, time step) is in contact/registry.hpp.
#include <tuple>
#include <type_traits>
#include <variant>

#include "granwave/contact/coulomb_spring.hpp"
#include "granwave/contact/frictionless.hpp"
#include "granwave/contact/hertz_normal.hpp"
#include "granwave/contact/linear_normal.hpp"
#include "granwave/contact/luding_normal.hpp"
#include "granwave/contact/parts.hpp"

namespace granwave {

template <class... Parts>
struct PartList {};

// Chosen by name, contact.normal.
using NormalParts = PartList<LinearNormal, HertzNormal, LudingNormal>;
// Chosen by their parameters: the first whose chosen_by holds (friction by contact.kt > 0).
using TangentialParts = PartList<Frictionless, CoulombSpring>;

namespace law_detail {

template <class Tuple>
struct AsVariant;
template <class... Laws>
struct AsVariant<std::tuple<Laws...>> {
  using type = std::variant<Laws...>;
};

template <class Normals, class Tangentials>
struct Product;
template <class... Normals, class... Tangentials>
struct Product<PartList<Normals...>, PartList<Tangentials...>> {
  static_assert((RegisteredNormalPart<Normals> && ...));
  static_assert((RegisteredTangentialPart<Tangentials> && ...));
  template <class Normal>
  using Row = std::tuple<ContactLaw<Normal, Tangentials>...>;
  using type = typename AsVariant<decltype(std::tuple_cat(std::declval<Row<Normals>>()...))>::type;
};

}  // namespace law_detail

// Every (normal, tangential) pair, normal-major in the lists' order.
using AnyContactLaw = law_detail::Product<NormalParts, TangentialParts>::type;

// Names for the laws that code and tests spell out.
using LinearFrictionless = ContactLaw<LinearNormal, Frictionless>;
using LinearFrictional = ContactLaw<LinearNormal, CoulombSpring>;
using HertzFrictionless = ContactLaw<HertzNormal, Frictionless>;
using HertzFrictional = ContactLaw<HertzNormal, CoulombSpring>;
using LudingFrictionless = ContactLaw<LudingNormal, Frictionless>;
using LudingFrictional = ContactLaw<LudingNormal, CoulombSpring>;

inline int history_size(const AnyContactLaw& law) {
  return std::visit([](const auto& l) { return std::decay_t<decltype(l)>::history_size; }, law);
}

}  // namespace granwave
