#include "granwave/integrate/pair_plan.hpp"

#include <algorithm>
#include <stdexcept>

namespace granwave {

namespace {

// Lo planes are kept while at least two thirds of the particles fill them; beyond that a
// plane would be mostly padding, and the few pairs left go to the general items.
std::size_t choose_planes(const std::vector<std::uint32_t>& lo_pairs) {
  const std::size_t n = lo_pairs.size();
  std::vector<std::size_t> filled;  // filled[s]: particles with more than s lo pairs
  for (std::uint32_t c : lo_pairs) {
    if (filled.size() < c) filled.resize(c, 0);
    for (std::uint32_t s = 0; s < c; ++s) ++filled[s];
  }
  std::size_t planes = 0;
  while (planes < filled.size() && 3 * filled[planes] >= 2 * n) ++planes;
  return planes;
}

// A multiple of 8 items (whole vectors) that is an odd multiple: planes then start in
// different cache sets.
std::size_t plane_stride(std::size_t width) {
  std::size_t stride = (width + 7) / 8 * 8;
  if ((stride / 8) % 2 == 0) stride += 8;
  return stride;
}

// Padding: lo = hi, put a metre plus four radii apart by the shift, so that it never
// touches and every value the kernel computes for it stays finite.
double padding_gap(double radius) { return 1.0 + 4.0 * radius; }

// item_of_entry of an entry not yet linked to its pair's item (an owned-owned pair's
// entry on the hi side).
constexpr std::uint32_t kMirror = 0xffffffffu;

// Mirrors: the partner (owned, lower id) lists this owner; partner lists are sorted.
void link_mirrors(const ParticleStore& p, const ContactList& list, PairPlan& plan) {
  for (std::size_t i = 0; i < list.n_owners(); ++i)
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      if (plan.item_of_entry[k] != kMirror) continue;
      const std::uint32_t j = list.partner[k];
      const auto first = list.partner_id.begin() + list.begin(j);
      const auto last = list.partner_id.begin() + list.end(j);
      const auto it = std::lower_bound(first, last, p.id[i]);
      if (it == last || *it != p.id[i])
        throw std::logic_error("pair plan: contact list is not symmetric");
      const std::size_t m = static_cast<std::size_t>(it - list.partner_id.begin());
      plan.item_of_entry[k] = plan.item_of_entry[m];
      plan.history_source[k] = static_cast<std::uint32_t>(m);
    }
}

// The items that are not in the lo planes: further lo pairs of a particle, and pairs whose
// lo is a ghost (plan_pairs' loop, counted).
std::size_t count_general_items(const ContactList& list, const std::vector<double>& sign,
                                std::size_t n_local, std::size_t planes) {
  std::size_t general = 0;
  for (std::size_t i = 0; i < list.n_owners(); ++i) {
    std::size_t slot = 0;
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const bool owner_is_lo = sign[k] > 0.0;
      if (!owner_is_lo && list.partner[k] < n_local) continue;
      if (!(owner_is_lo && slot++ < planes)) ++general;
    }
  }
  return general;
}

void reserve_items(PairPlan& plan, std::size_t items) {
  for (auto* v : {&plan.lo, &plan.hi}) v->reserve(items);
  for (auto* v : {&plan.sx, &plan.sy, &plan.sz, &plan.radius_lo, &plan.radius_hi})
    v->reserve(items);
  plan.entry.reserve(items);
}

}  // namespace

PairPlan plan_pairs(const ParticleStore& p, const ContactList& list) {
  PairPlan plan;
  const std::size_t entries = list.n_entries(), n_local = p.n_local(), owners = list.n_owners();
  plan.item_of_entry.assign(entries, 0);
  std::vector<double> sign(entries, 1.0);  // +1 where the owner is lo
  plan.history_source.resize(entries);
  for (std::size_t k = 0; k < entries; ++k) plan.history_source[k] = static_cast<std::uint32_t>(k);

  // Partners are sorted by id, so the entries with the owner as lo are the last ones.
  std::vector<std::uint32_t> lo_pairs(owners, 0);
  plan.first_lo_entry.resize(owners);
  for (std::size_t i = 0; i < owners; ++i) {
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      sign[k] = p.id[i] < list.partner_id[k] ? 1.0 : -1.0;
      lo_pairs[i] += sign[k] > 0.0;
    }
    plan.first_lo_entry[i] = static_cast<std::uint32_t>(list.end(i) - lo_pairs[i]);
  }
  plan.planes = choose_planes(lo_pairs);
  for (std::size_t i = 0; i < owners; ++i)
    if (lo_pairs[i] > plan.planes) plan.beyond_planes.push_back(static_cast<std::uint32_t>(i));
  plan.plane_width = owners;
  plan.plane_stride = plane_stride(owners);
  const std::size_t padded = plan.planes * plan.plane_stride;
  // Sized once: growing one item at a time would leave up to as much again unused.
  reserve_items(plan, padded + count_general_items(list, sign, n_local, plan.planes));
  plan.lo.resize(padded);
  plan.hi.resize(padded);
  plan.sx.resize(padded);
  plan.sy.assign(padded, 0.0);
  plan.sz.assign(padded, 0.0);
  plan.radius_lo.resize(padded);
  plan.radius_hi.resize(padded);
  plan.entry.assign(padded, PairPlan::kNoEntry);
  for (std::size_t w = 0; w < padded; ++w) {
    const std::size_t i = std::min(w % plan.plane_stride, owners - 1);
    plan.lo[w] = plan.hi[w] = i;
    plan.radius_lo[w] = plan.radius_hi[w] = p.radius[i];
    plan.sx[w] = padding_gap(p.radius[i]);
  }

  // Items: entries whose owner is lo (the first ones in the planes), and entries whose
  // partner is a ghost.
  for (std::size_t i = 0; i < owners; ++i) {
    std::size_t slot = 0;
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const std::uint32_t j = list.partner[k];
      const bool owner_is_lo = sign[k] > 0.0;
      if (!owner_is_lo && j < n_local) {
        plan.item_of_entry[k] = kMirror;
        continue;
      }
      std::size_t w = 0;
      if (owner_is_lo && slot < plan.planes) {
        w = slot++ * plan.plane_stride + i;
      } else {
        w = plan.items();
        for (auto* v : {&plan.lo, &plan.hi}) v->emplace_back();
        for (auto* v : {&plan.sx, &plan.sy, &plan.sz, &plan.radius_lo, &plan.radius_hi})
          v->emplace_back();
        plan.entry.emplace_back();
      }
      plan.item_of_entry[k] = static_cast<std::uint32_t>(w);
      const double s = sign[k];  // shift seen from lo, exactly
      plan.lo[w] = owner_is_lo ? i : j;
      plan.hi[w] = owner_is_lo ? j : i;
      plan.sx[w] = s * list.shift(k).x;
      plan.sy[w] = s * list.shift(k).y;
      plan.sz[w] = s * list.shift(k).z;
      plan.entry[w] = static_cast<std::uint32_t>(k);
      plan.radius_lo[w] = p.radius[plan.lo[w]];
      plan.radius_hi[w] = p.radius[plan.hi[w]];
    }
  }
  link_mirrors(p, list, plan);
  plan.owned_entries.assign(plan.items(), 0);
  for (std::size_t k = 0; k < entries; ++k) ++plan.owned_entries[plan.item_of_entry[k]];
  plan.entry_offset = list.offset;
  return plan;
}

}  // namespace granwave
