#include "granwave/integrate/force_pass.hpp"

#include <stdexcept>

#include "evaluate_items.hpp"
#include "gather_forces.hpp"

namespace granwave {

// Every element is overwritten by the pass, so no clearing is needed.
void ContactRecord::resize(std::size_t n) {
  energy.resize(n);
  for (auto& m : moment) m.resize(n);
  contacts.resize(n);
}

void start_results(const PairPlan& plan, const ContactList& contacts, PairResults& results) {
  const std::size_t items = plan.items(), h = static_cast<std::size_t>(contacts.history_size());
  results.touching.resize(items);
  results.history.resize(items * h);
  for (std::size_t w = 0; w < items; ++w) {
    const std::size_t e = plan.entry[w];
    const bool padding = e == PairPlan::kNoEntry;
    results.touching[w] = padding ? 0 : contacts.touching[e];
    for (std::size_t k = 0; k < h; ++k)
      results.history[k * items + w] = padding ? 0.0 : contacts.history[e * h + k];
  }
}

void store_history(const PairPlan& plan, const PairResults& results, ContactList& contacts) {
  const std::size_t items = plan.items(), h = static_cast<std::size_t>(contacts.history_size());
  if (results.history.size() != items * h)
    throw std::logic_error("store_history: results do not belong to this plan");
  for (std::size_t w = 0; w < items; ++w) {
    if (plan.entry[w] == PairPlan::kNoEntry) continue;
    contacts.touching[plan.entry[w]] = static_cast<std::uint8_t>(results.touching[w]);
    for (std::size_t k = 0; k < h; ++k)
      contacts.history[plan.entry[w] * h + k] = results.history[k * items + w];
  }
  sync_mirrors(plan, contacts);
}

namespace {

// Sizes the columns the pass writes; values per side take two per item.
template <class Law, bool kRecord>
void resize_results(PairResults& r, std::size_t items) {
  for (auto* v : {&r.fx, &r.fy, &r.fz}) v->resize(items);
  if constexpr (Law::TangentialType::is_active)
    for (auto& t : r.torque) t.resize(2 * items);
  if constexpr (kRecord) {
    for (auto* v : {&r.half_energy, &r.lever_lo, &r.lever_hi}) v->resize(items);
    for (auto& n : r.normal) n.resize(items);
  }
}

template <class Law, bool kRecord>
ForcePassStats force_pass(const Law& law, double dt, ParticleStore& p, ContactList& list,
                          const PairPlan& plan, PairResults& r, ContactRecord* record) {
  if (r.touching.size() != plan.items())
    throw std::logic_error("force pass: the results do not belong to the pair plan");
  resize_results<Law, kRecord>(r, plan.items());
  const std::int64_t changes = detail::evaluate_items<Law, kRecord>(law, dt, p, plan, r);
  detail::gather_forces<Law, kRecord>(p, list, plan, r, record);
  return {changes};
}

void apply_background_damping(const BackgroundDamping& damping, ParticleStore& p) {
  if (damping.gamma_b == 0.0 && damping.gamma_br == 0.0) return;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    const double rotational = damping.gamma_br * p.radius[i] * p.radius[i];
    for (int d = 0; d < 3; ++d) {
      p.f[d][i] -= damping.gamma_b * p.v[d][i];
      p.t[d][i] -= rotational * p.w[d][i];
    }
  }
}

}  // namespace

ForcePassStats compute_forces(const AnyContactLaw& law, const BackgroundDamping& damping, double dt,
                              ParticleStore& particles, ContactList& contacts, const PairPlan& plan,
                              PairResults& results, ContactRecord* record) {
  if (record) record->resize(particles.n_local());
  const ForcePassStats stats = std::visit(
      [&](const auto& l) {
        using Law = std::decay_t<decltype(l)>;
        return record ? force_pass<Law, true>(l, dt, particles, contacts, plan, results, record)
                      : force_pass<Law, false>(l, dt, particles, contacts, plan, results, nullptr);
      },
      law);
  apply_background_damping(damping, particles);
  return stats;
}

ForcePassStats compute_forces(const AnyContactLaw& law, const BackgroundDamping& damping, double dt,
                              ParticleStore& particles, ContactList& contacts,
                              ContactRecord* record) {
  const PairPlan plan = plan_pairs(particles, contacts);
  PairResults results;
  start_results(plan, contacts, results);
  const ForcePassStats stats =
      compute_forces(law, damping, dt, particles, contacts, plan, results, record);
  store_history(plan, results, contacts);
  return stats;
}

}  // namespace granwave
