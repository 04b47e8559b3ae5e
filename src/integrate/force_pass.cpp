#include "granwave/integrate/force_pass.hpp"

#include <stdexcept>
#include <utility>

#include "granwave/integrate/contact_state.hpp"
#include "kernel_dispatch.hpp"

namespace granwave {

// Every element is overwritten by the pass, so no clearing is needed.
void ContactRecord::resize(std::size_t n) {
  energy.resize(n);
  for (auto& m : moment) m.resize(n);
  contacts.resize(n);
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

ForcePassStats compute_forces(const AnyContactLaw& law, const BackgroundDamping& damping, double dt,
                              ParticleStore& particles, ContactState& contacts,
                              ContactRecord* record) {
  if (!contacts.planned()) throw std::logic_error("force pass: the contacts have no pair plan");
  if (record) record->resize(particles.n_local());
  const ForcePassStats stats = detail::dispatch_contact_forces(law, dt, particles, contacts.plan(),
                                                               contacts.results(), record);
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
