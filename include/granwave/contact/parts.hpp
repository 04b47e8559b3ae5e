#pragma once
// What a contact-law part must provide. A law is a normal part plus a tangential part
// (and later, say, a rolling part), composed at compile time by ContactLaw. Each part
// owns `history_size` doubles of per-contact history, which the contact list stores and
// zeroes when the contact opens.
#include <array>
#include <concepts>
#include <cstddef>
#include <span>
#include <string_view>

#include "granwave/contact/law_keys.hpp"

namespace granwave {

// One contact's history values: consecutive in a contact-list entry (stride 1), or one
// column per value in the force pass's item-ordered arrays (stride = number of items),
// where consecutive contacts are consecutive in memory and the pass vectorises.
struct History {
  double* data;
  std::size_t stride = 1;
  History(double* values, std::size_t value_stride = 1) : data(values), stride(value_stride) {}
  double& operator[](int k) const { return data[static_cast<std::size_t>(k) * stride]; }
};

struct NormalResult {
  double force = 0.0;      // along n (positive = repulsive), dashpot included
  double coulomb = 0.0;    // normal force that sets the Coulomb limit of friction
  double energy = 0.0;     // elastic energy stored in the contact
  double stiffness = 0.0;  // tangent stiffness d f/d delta of the elastic part
};

// Parts are evaluated for every candidate pair, touching or not, and their results are
// discarded for open pairs. They should not branch on their inputs (write `a ? b : c`
// with both sides computed), or the force pass stays scalar for their law, and must not
// trap on the meaningless inputs of an open pair (negative overlap).
template <class P>
concept NormalPart = requires(const P part, History history) {
  { P::history_size } -> std::convertible_to<int>;
  // force(overlap, overlap rate, reduced radius a_i a_j/(a_i+a_j), history)
  { part.force(1.0, 0.0, 1.0, history) } -> std::same_as<NormalResult>;
};

struct TangentialResult {
  double force[3] = {0.0, 0.0, 0.0};  // on the lower-id particle
  double energy = 0.0;
};

template <class P>
concept TangentialPart = requires(const P part, const double* n, const double* vt,
                                  History history) {
  { P::history_size } -> std::convertible_to<int>;
  { P::is_active } -> std::convertible_to<bool>;
  // force(unit normal, tangential relative velocity, Coulomb normal force, dt, history)
  { part.force(n, vt, 1.0, 1.0, history) } -> std::same_as<TangentialResult>;
};

// Where the contact's lever arm ends: at the contact point, a' = a - delta/2 (the thesis's
// choice, physics.md 2), or at the full radius a, as LAMMPS and LIGGGHTS do. It sets both
// the spin part of the surface velocity and the torque; the recorded stress always uses
// the contact point.
enum class LeverArm { contact_point, radius };

// The share of the overlap taken off the radius: a' = a - share * delta. A number rather
// than a branch, so that the pair loop stays one vectorised body for either choice.
constexpr double lever_overlap_share(LeverArm arm) { return arm == LeverArm::radius ? 0.0 : 0.5; }

// The input's name for it (contact.lever_arm); anything but "radius" is the contact point,
// the names having been checked when the input was read.
constexpr LeverArm lever_arm_named(std::string_view name) {
  return name == "radius" ? LeverArm::radius : LeverArm::contact_point;
}

// How a normal part may be linearised about a static overlap. The lattice (Bloch) model
// needs an elastic, history-free law; the eigen solver's frozen network also needs one
// stiffness for every contact, whatever its overlap.
enum class Linearisation { none, elastic, constant };

// The normal dashpot gamma_n, read by every normal part (and by the time-step estimate).
inline constexpr LawKey kNormalDashpotKey{"gamma_n",
                                          0.0,
                                          "kg/s",
                                          KeyRule::at_least(0.0),
                                          KeyChecked::always,
                                          "normal dashpot: f += gamma_n d(delta)/dt"};

// What the registry (laws.hpp) needs of a part besides its force: the name an input
// chooses it by (normal parts) or the parameters that choose it (tangential parts), its
// input keys, and a factory from their values. Normal parts also say how stiff they are
// for the time step and whether the lattice and eigen models may linearise them.
template <class P>
concept RegisteredNormalPart = NormalPart<P> &&
    requires(const P part, const LawParameters& values) {
  { P::name } -> std::convertible_to<std::string_view>;
  {std::span<const LawKey>(P::keys)};
  { P::linearisation } -> std::convertible_to<Linearisation>;
  { P::from(values) } -> std::same_as<P>;
  // The stiffness k that sets the contact duration t_c = pi / sqrt(k/m - ...).
  { part.time_step_stiffness(1.0) } -> std::same_as<double>;
};

template <class P>
concept RegisteredTangentialPart = TangentialPart<P> &&
    requires(const P part, const LawParameters& values) {
  { P::name } -> std::convertible_to<std::string_view>;
  {std::span<const LawKey>(P::keys)};
  { P::chosen_by(values) } -> std::same_as<bool>;
  { P::from(values) } -> std::same_as<P>;
  // The spring of a sticking contact, for the lattice and eigen matrices.
  { part.tangent_stiffness() } -> std::same_as<double>;
};

template <NormalPart Normal, TangentialPart Tangential>
struct ContactLaw {
  using NormalType = Normal;
  using TangentialType = Tangential;
  Normal normal;
  Tangential tangential;
  double lever_share = lever_overlap_share(LeverArm::contact_point);
  static constexpr int history_size = Normal::history_size + Tangential::history_size;
  static constexpr int tangential_offset = Normal::history_size;
};

}  // namespace granwave
