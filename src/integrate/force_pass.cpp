#include "granwave/integrate/force_pass.hpp"

#include <stdexcept>
#include <utility>

#include "evaluate_items.hpp"
#include "gather_forces.hpp"
#include "granwave/integrate/contact_state.hpp"

namespace granwave {

// Every element is overwritten by the pass, so no clearing is needed.
void ContactRecord::resize(std::size_t n) {
  energy.resize(n);
  for (auto& m : moment) m.resize(n);
  contacts.resize(n);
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
ForcePassStats force_pass(const Law& law, double dt, ParticleStore& p, const PairPlan& plan,
                          PairResults& r, ContactRecord* record) {
  if (r.touching.size() != plan.items())
    throw std::logic_error("force pass: the results do not belong to the pair plan");
  resize_results<Law, kRecord>(r, plan.items());
  const std::int64_t changes = detail::evaluate_items<Law, kRecord>(law, dt, p, plan, r);
  detail::gather_forces<Law, kRecord>(p, plan, r, record);
  return {changes};
}

}  // namespace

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

ForcePassStats compute_forces(const AnyContactLaw& law, const BackgroundDamping& damping, double dt,
                              ParticleStore& particles, ContactState& contacts,
                              ContactRecord* record) {
  if (!contacts.planned()) throw std::logic_error("force pass: the contacts have no pair plan");
  if (record) record->resize(particles.n_local());
  const PairPlan& plan = contacts.plan();
  PairResults& results = contacts.results();
  const ForcePassStats stats = std::visit(
      [&](const auto& l) {
        using Law = std::decay_t<decltype(l)>;
        return record ? force_pass<Law, true>(l, dt, particles, plan, results, record)
                      : force_pass<Law, false>(l, dt, particles, plan, results, nullptr);
      },
      law);
  apply_background_damping(damping, particles);
  return stats;
}

ForcePassStats compute_forces(const AnyContactLaw& law, const BackgroundDamping& damping, double dt,
                              ParticleStore& particles, ContactList& contacts,
                              ContactRecord* record) {
  ContactState state(std::move(contacts));
  state.replan(particles);
  const ForcePassStats stats = compute_forces(law, damping, dt, particles, state, record);
  contacts = state.release();
  return stats;
}

}  // namespace granwave
