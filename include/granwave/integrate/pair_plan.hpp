#pragma once
// Which contacts this rank evaluates, once each. The full contact list names every pair
// on both sides; the plan keeps one "work item" per pair with an owned particle: the pair
// evaluated in its canonical orientation (lower global id first, "lo"). A pair of two
// owned particles is one item; a pair with a ghost is an item on both ranks, computed
// from bitwise equal inputs. Every entry of the list points at its item, so a particle
// sums its contacts in partner-id order from the items, whatever the decomposition.
//
// While the plan lasts, each pair's history lives in the force pass's item columns; at a
// hand-back (integrate/contact_state.hpp) it goes to the list entry of the item (seen from
// lo), and from there to the other entry of an owned-owned pair, its mirror.
//
// Item order: the first `planes * plane_stride` items are lo planes. Item s * plane_stride + i
// is owned particle i's s-th pair with a higher-id partner, so along a plane lo is the
// loop index and its data are read with plain vector loads, not gathers. A particle with
// fewer such pairs has a padding item there (no list entry, never touching, never read by
// the gather; so are the items between a plane's end and the next plane's start). The
// other items (further pairs, and pairs whose lo is a ghost) follow.
#include <cstdint>
#include <vector>

#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/core/staggered_allocator.hpp"

namespace granwave {

struct PairPlan {
  // Work items, structure of arrays.
  // Store indices, 64-bit like the doubles: the item loop then holds as many items per
  // vector as doubles (a narrower type makes the compiler widen every double column).
  // Staggered columns (staggered_allocator.hpp): the item loop reads them all at one index.
  StaggeredColumn<std::uint64_t> lo, hi;
  StaggeredColumn<double> sx, sy, sz;            // periodic shift for r_lo - r_hi
  StaggeredColumn<double> radius_lo, radius_hi;  // radii are constant: no gathers for them
  StaggeredColumn<std::uint32_t> entry;  // list entry holding the history (kNoEntry: padding)
  StaggeredColumn<std::uint64_t> owned_entries;  // list entries of this rank naming the item (0-2)
  // Lo planes: plane_width = owned particles; plane s starts at item s * plane_stride.
  // The stride is padded so that the planes do not start at the same offset modulo
  // 4 KiB, where the cache would map the rows of all planes to the same sets.
  std::size_t planes = 0, plane_width = 0, plane_stride = 0;
  // Per list entry: its item. The force pass's per-side columns hold every item's value
  // for lo followed by the value for hi: an entry reads item w's at w if its owner is the
  // item's lo particle (partner id higher), at items + w if it is hi.
  StaggeredColumn<std::uint32_t> item_of_entry;
  // Per list entry that is a mirror: the entry it copies history from (else itself).
  std::vector<std::uint32_t> history_source;
  // Per owned particle, the range of its list entries (a copy of the list's offsets, so
  // that the force pass needs the plan alone).
  std::vector<std::uint32_t> entry_offset;
  // Per owned particle: its first entry whose partner has a higher id. The entries before
  // it have the particle as hi, and subtract the item's force (lo's) instead of adding it.
  std::vector<std::uint32_t> first_lo_entry;
  // The owned particles with more such pairs than planes, in increasing order.
  std::vector<std::uint32_t> beyond_planes;

  static constexpr std::uint32_t kNoEntry = 0xffffffffu;
  std::size_t items() const { return lo.size(); }
};

PairPlan plan_pairs(const ParticleStore& particles, const ContactList& contacts);

}  // namespace granwave
