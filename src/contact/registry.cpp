// The run-time table of laws.hpp's parts. Each entry's functions are instantiated from the
// part's own declarations, so a part added to a list needs nothing here.
#include "granwave/contact/registry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace granwave {
namespace {

template <class Normal, class... Tangentials>
AnyContactLaw compose(const LawParameters& p, double lever_share, PartList<Tangentials...>) {
  AnyContactLaw law;
  const bool chosen =
      ((Tangentials::chosen_by(p) &&
        (law = ContactLaw<Normal, Tangentials>{Normal::from(p), Tangentials::from(p), lever_share},
         true)) ||
       ...);
  if (!chosen) throw std::logic_error("no tangential contact part is chosen by these parameters");
  return law;
}

template <class Normal>
NormalLawEntry normal_entry() {
  NormalLawEntry e;
  e.name = Normal::name;
  e.keys = Normal::keys;
  e.linearisation = Normal::linearisation;
  e.make = [](const LawParameters& p, double lever_share) {
    return compose<Normal>(p, lever_share, TangentialParts{});
  };
  e.time_step_stiffness = [](const LawParameters& p, double overlap) {
    return Normal::from(p).time_step_stiffness(overlap);
  };
  e.at_rest = [](const LawParameters& p, double overlap) {
    // A history-free part ignores the radius and the history; at rest there is no rate.
    const NormalResult r = Normal::from(p).force(overlap, 0.0, 1.0, History(nullptr));
    return StaticContact{r.stiffness, r.force};
  };
  return e;
}

template <class Tangential>
TangentialLawEntry tangential_entry() {
  TangentialLawEntry e;
  e.name = Tangential::name;
  e.keys = Tangential::keys;
  e.active = Tangential::is_active;
  e.chosen_by = [](const LawParameters& p) { return Tangential::chosen_by(p); };
  e.tangent_stiffness = [](const LawParameters& p) {
    return Tangential::from(p).tangent_stiffness();
  };
  return e;
}

template <class... Normals>
std::array<NormalLawEntry, sizeof...(Normals)> normal_table(PartList<Normals...>) {
  return {normal_entry<Normals>()...};
}
template <class... Tangentials>
std::array<TangentialLawEntry, sizeof...(Tangentials)> tangential_table(PartList<Tangentials...>) {
  return {tangential_entry<Tangentials>()...};
}

const auto& normal_entries() {
  static const auto table = normal_table(NormalParts{});
  return table;
}
const auto& tangential_entries() {
  static const auto table = tangential_table(TangentialParts{});
  return table;
}

constexpr std::array kSharedNormalKeys{kNormalDashpotKey};

void add_keys(std::vector<LawKey>& out, std::span<const LawKey> keys, KeyChecked checked) {
  for (const LawKey& key : keys) {
    if (key.checked != checked) continue;
    const auto same = [&](const LawKey& known) { return known.name == key.name; };
    if (std::none_of(out.begin(), out.end(), same)) out.push_back(key);
  }
}

std::vector<LawKey> collect_keys() {
  std::vector<LawKey> keys;
  for (const KeyChecked checked : {KeyChecked::always, KeyChecked::when_chosen}) {
    for (const NormalLawEntry& law : normal_entries()) add_keys(keys, law.keys, checked);
    add_keys(keys, kSharedNormalKeys, checked);
    for (const TangentialLawEntry& law : tangential_entries()) add_keys(keys, law.keys, checked);
  }
  return keys;
}

}  // namespace

std::span<const NormalLawEntry> normal_laws() { return normal_entries(); }
std::span<const TangentialLawEntry> tangential_laws() { return tangential_entries(); }
std::span<const LawKey> shared_normal_keys() { return kSharedNormalKeys; }

const NormalLawEntry* find_normal_law(std::string_view name) {
  for (const NormalLawEntry& law : normal_entries())
    if (law.name == name) return &law;
  return nullptr;
}

const TangentialLawEntry& tangential_law_for(const LawParameters& values) {
  for (const TangentialLawEntry& law : tangential_entries())
    if (law.chosen_by(values)) return law;
  throw std::logic_error("no tangential contact part is chosen by these parameters");
}

std::vector<std::string_view> normal_law_names(Linearisation at_least) {
  std::vector<std::string_view> names;
  for (const NormalLawEntry& law : normal_entries())
    if (law.linearisation >= at_least) names.push_back(law.name);
  return names;
}

const std::vector<LawKey>& registered_law_keys() {
  static const std::vector<LawKey> keys = collect_keys();
  return keys;
}

double contact_duration(double k, double gamma_n, double reduced_mass) {
  const double eta0 = gamma_n / (2.0 * reduced_mass);
  const double omega2 = k / reduced_mass - eta0 * eta0;
  // An overdamped contact does not bounce, but its spring still limits the time step:
  // fall back to the undamped duration.
  return std::numbers::pi / std::sqrt(omega2 > 0.0 ? omega2 : k / reduced_mass);
}

double contact_duration(const NormalLawEntry& law, const LawParameters& values,
                        double typical_overlap, double reduced_mass) {
  return contact_duration(law.time_step_stiffness(values, typical_overlap),
                          values[kNormalDashpotKey.name], reduced_mass);
}

LawParameters::LawParameters() {
  for (const LawKey& key : registered_law_keys()) values_.push_back(key.default_value);
}

std::size_t LawParameters::index_of(std::string_view name) {
  const std::vector<LawKey>& keys = registered_law_keys();
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i].name == name) return i;
  throw std::out_of_range("no contact-law part registers the key '" + std::string(name) + "'");
}

}  // namespace granwave
