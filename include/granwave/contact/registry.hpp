#pragma once
// The contact-law registry at run time: what config, setup, the lattice model and eigen
// ask instead of comparing law names. One entry per part of laws.hpp's lists, built from
// the parts' own declarations (parts.hpp, RegisteredNormalPart/RegisteredTangentialPart).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "granwave/contact/law_keys.hpp"
#include "granwave/contact/laws.hpp"

namespace granwave {

// A normal contact at rest at a given overlap: its tangent stiffness d f/d delta and its
// force, for the lattice and eigen matrices.
struct StaticContact {
  double stiffness = 0.0;
  double force = 0.0;
};

struct NormalLawEntry {
  std::string_view name;  // contact.normal
  std::span<const LawKey> keys;
  Linearisation linearisation = Linearisation::none;
  // The law with this normal part and the tangential part the parameters choose.
  AnyContactLaw (*make)(const LawParameters&, double lever_share) = nullptr;
  double (*time_step_stiffness)(const LawParameters&, double typical_overlap) = nullptr;
  // Meaningful only when linearisation != none.
  StaticContact (*at_rest)(const LawParameters&, double overlap) = nullptr;
};

struct TangentialLawEntry {
  std::string_view name;
  std::span<const LawKey> keys;
  bool active = false;  // exerts a tangential force at all
  bool (*chosen_by)(const LawParameters&) = nullptr;
  double (*tangent_stiffness)(const LawParameters&) = nullptr;
};

std::span<const NormalLawEntry> normal_laws();
std::span<const TangentialLawEntry> tangential_laws();
// Keys read by every normal part (the dashpot gamma_n).
std::span<const LawKey> shared_normal_keys();

// nullptr when no normal part has that name.
const NormalLawEntry* find_normal_law(std::string_view name);
// The first tangential part whose chosen_by holds (std::logic_error if none does).
const TangentialLawEntry& tangential_law_for(const LawParameters& values);
// The names of the normal parts that satisfy `linearisation` >= `at_least`, in order.
std::vector<std::string_view> normal_law_names(Linearisation at_least = Linearisation::none);

// Every registered key once: first those checked always (the normal parts', the shared
// ones, the tangential parts'), then those checked only for their own law; within each
// group in the lists' order. This is the order of the keys in the input documentation
// and of LawParameters.
const std::vector<LawKey>& registered_law_keys();

// The duration of a two-particle collision with reduced mass `reduced_mass` under a
// linear spring k and dashpot gamma_n: pi / sqrt(k/m - (gamma_n/2m)^2), or the undamped
// pi / sqrt(k/m) for an overdamped contact.
double contact_duration(double k, double gamma_n, double reduced_mass);
// The law's t_c at the typical overlap, which sets the automatic dt and the dt guard.
double contact_duration(const NormalLawEntry& law, const LawParameters& values,
                        double typical_overlap, double reduced_mass);

}  // namespace granwave
