#pragma once
// Linked cells plus a Verlet list with skin. The list is the full contact list of
// core/contact_list.hpp: every pair whose surfaces are closer than `skin`, on both sides,
// partners sorted by global id, with the periodic shift of the pair seen from its owner.
#include <array>
#include <cstddef>
#include <vector>

#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/domain/box.hpp"
#include "granwave/domain/communicator.hpp"

namespace granwave {

class NeighborList {
 public:
  explicit NeighborList(double skin) : skin_(skin) {}

  double skin() const { return skin_; }
  std::size_t builds() const { return builds_; }

  // Rebuilds `contacts` for the owned particles against owned and ghost particles, keeping
  // the history of pairs it already had. Throws std::invalid_argument when a periodic
  // box is too small for the nearest-image rule (length < 2 * interaction range).
  // `binning` (may be null: a serial store) says how a slab bins its ghosts along z.
  void build(const ParticleStore& particles, const Box& box, ContactList& contacts,
             const HaloBinning* binning = nullptr);

  // Largest displacement of an owned particle since the last build, squared. The list is
  // valid while every particle moved less than skin/2 (reduce over ranks first).
  double max_displacement2(const ParticleStore& particles) const;
  bool stale(double global_max_displacement2) const {
    return 4.0 * global_max_displacement2 > skin_ * skin_;
  }

 private:
  double skin_;
  std::size_t builds_ = 0;
  std::array<std::vector<double>, 3> r_at_build_;
};

// Every pair closer than the skin by testing all pairs (tests' reference).
void build_brute_force(const ParticleStore& particles, const Box& box, double skin,
                       ContactList& contacts);

}  // namespace granwave
