#include "granwave/integrate/contact_state.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace granwave {

namespace {

// Sizes the item columns of `plan` and fills them from the list entries that hold each
// pair's history (padding items start open, with zero history).
void take_history(const PairPlan& plan, const ContactList& list, PairResults& results) {
  const std::size_t items = plan.items(), h = static_cast<std::size_t>(list.history_size());
  results.touching.resize(items);
  results.history.resize(items * h);
  for (std::size_t w = 0; w < items; ++w) {
    const std::size_t e = plan.entry[w];
    const bool padding = e == PairPlan::kNoEntry;
    results.touching[w] = padding ? 0 : list.touching[e];
    for (std::size_t k = 0; k < h; ++k)
      results.history[k * items + w] = padding ? 0.0 : list.history[e * h + k];
  }
}

}  // namespace

void ContactState::hand_back() const {
  if (!behind_) return;
  const std::size_t items = plan_.items(), h = static_cast<std::size_t>(list_.history_size());
  if (results_.history.size() != items * h || plan_.history_source.size() != list_.n_entries())
    throw std::logic_error("contact state: the item columns do not belong to the list");
  for (std::size_t w = 0; w < items; ++w) {
    const std::size_t e = plan_.entry[w];
    if (e == PairPlan::kNoEntry) continue;
    list_.touching[e] = static_cast<std::uint8_t>(results_.touching[w]);
    for (std::size_t k = 0; k < h; ++k) list_.history[e * h + k] = results_.history[k * items + w];
  }
  // Mirrors copy the entry of their pair's item, which is now current.
  for (std::size_t k = 0; k < plan_.history_source.size(); ++k) {
    const std::size_t m = plan_.history_source[k];
    if (m == k) continue;
    list_.touching[k] = list_.touching[m];
    std::copy_n(list_.history.begin() + m * h, h, list_.history.begin() + k * h);
  }
  behind_ = false;
}

ContactList& ContactState::edit() {
  hand_back();
  plan_ = PairPlan{};
  planned_ = false;
  return list_;
}

void ContactState::adopt(ContactList list) {
  plan_ = PairPlan{};
  planned_ = behind_ = false;
  list_ = std::move(list);
}

ContactList ContactState::release() {
  ContactList out = std::move(edit());
  list_ = ContactList(out.history_size());
  return out;
}

void ContactState::replan(const ParticleStore& particles) {
  hand_back();
  plan_ = plan_pairs(particles, list_);
  take_history(plan_, list_, results_);
  planned_ = true;
}

}  // namespace granwave
