#pragma once
// Which contacts this rank evaluates, once each. The full contact list names every pair
// on both sides; the plan keeps one "work item" per pair with an owned particle: the pair
// evaluated in its canonical orientation (lower global id first, "lo"). A pair of two
// owned particles is one item; a pair with a ghost is an item on both ranks, computed
// from bitwise equal inputs. Every entry of the list points at its item, so a particle
// sums its contacts in partner-id order from the items, whatever the decomposition.
//
// Contact history lives in the list entry of the item (seen from lo); the other entry of
// an owned-owned pair is a mirror whose history is refreshed by sync_mirrors().
#include <cstdint>
#include <vector>

#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"

namespace granwave {

struct PairPlan {
  // Work items, structure of arrays.
  // Store indices, 64-bit like the doubles: the item loop then holds as many items per
  // vector as doubles (a narrower type makes the compiler widen every double column).
  std::vector<std::uint64_t> lo, hi;
  std::vector<double> sx, sy, sz;            // periodic shift for r_lo - r_hi
  std::vector<double> radius_lo, radius_hi;  // radii are constant: no gathers for them
  std::vector<std::uint32_t> entry;          // list entry holding the history
  // Per list entry: its item, and its side: an index into the force pass's per-side
  // columns, which hold every item's value for lo followed by the value for hi (side w
  // where the owner is the item's lo particle, items + w where it is hi).
  std::vector<std::uint32_t> item_of_entry;
  std::vector<std::uint32_t> side_of_entry;
  // Per list entry that is a mirror: the entry it copies history from (else itself).
  std::vector<std::uint32_t> history_source;

  std::size_t items() const { return lo.size(); }
};

PairPlan plan_pairs(const ParticleStore& particles, const ContactList& contacts);

// Copies each item's history and contact state into the mirror entries, so that every
// entry holds the pair's current history (before migration, rebuilds and checkpoints).
void sync_mirrors(const PairPlan& plan, ContactList& contacts);

}  // namespace granwave
