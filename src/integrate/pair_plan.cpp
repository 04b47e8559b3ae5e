#include "granwave/integrate/pair_plan.hpp"

#include <algorithm>
#include <stdexcept>

namespace granwave {

PairPlan plan_pairs(const ParticleStore& p, const ContactList& list) {
  PairPlan plan;
  const std::size_t entries = list.n_entries(), n_local = p.n_local();
  plan.item_of_entry.assign(entries, 0);
  std::vector<double> sign(entries, 1.0);  // +1 where the owner is lo
  plan.history_source.resize(entries);
  for (std::size_t k = 0; k < entries; ++k) plan.history_source[k] = static_cast<std::uint32_t>(k);
  constexpr std::uint32_t kMirror = 0xffffffffu;
  // Items first: entries whose owner is lo, and entries whose partner is a ghost.
  for (std::size_t i = 0; i < list.n_owners(); ++i)
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const std::uint32_t j = list.partner[k];
      const bool owner_is_lo = p.id[i] < list.partner_id[k];
      sign[k] = owner_is_lo ? 1.0 : -1.0;
      if (!owner_is_lo && j < n_local) {
        plan.item_of_entry[k] = kMirror;
        continue;
      }
      plan.item_of_entry[k] = static_cast<std::uint32_t>(plan.lo.size());
      const double s = sign[k];  // shift seen from lo, exactly
      plan.lo.push_back(owner_is_lo ? i : j);
      plan.hi.push_back(owner_is_lo ? j : i);
      plan.sx.push_back(s * list.shift[0][k]);
      plan.sy.push_back(s * list.shift[1][k]);
      plan.sz.push_back(s * list.shift[2][k]);
      plan.entry.push_back(static_cast<std::uint32_t>(k));
    }
  // Mirrors: the partner (owned, lower id) lists this owner; partner lists are sorted.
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
  const auto items = static_cast<std::uint32_t>(plan.items());
  plan.side_of_entry.resize(entries);
  for (std::size_t k = 0; k < entries; ++k)
    plan.side_of_entry[k] = plan.item_of_entry[k] + (sign[k] > 0.0 ? 0 : items);
  return plan;
}

void sync_mirrors(const PairPlan& plan, ContactList& list) {
  const std::size_t h = static_cast<std::size_t>(list.history_size());
  for (std::size_t k = 0; k < plan.history_source.size(); ++k) {
    const std::size_t m = plan.history_source[k];
    if (m == k) continue;
    list.touching[k] = list.touching[m];
    std::copy_n(list.history.begin() + m * h, h, list.history.begin() + k * h);
  }
}

}  // namespace granwave
