#include "granwave/integrate/integrator.hpp"

#include <cmath>
#include <utility>
#include <variant>
#include <vector>

namespace granwave {

void kick(ParticleStore& p, double half_dt) {
  const std::size_t n = p.n_local();
  for (int d = 0; d < 3; ++d) {
    double* v = p.v[d].data();
    double* w = p.w[d].data();
    const double* f = p.f[d].data();
    const double* t = p.t[d].data();
    const double* inv_m = p.inv_mass.data();
    const double* inv_i = p.inv_inertia.data();
    for (std::size_t i = 0; i < n; ++i) {
      v[i] += half_dt * inv_m[i] * f[i];
      w[i] += half_dt * inv_i[i] * t[i];
    }
  }
}

void drift(ParticleStore& p, double dt) {
  const std::size_t n = p.n_local();
  for (int d = 0; d < 3; ++d) {
    double* r = p.r[d].data();
    double* phi = p.phi[d].data();
    const double* v = p.v[d].data();
    const double* w = p.w[d].data();
    for (std::size_t i = 0; i < n; ++i) {
      r[i] += dt * v[i];
      phi[i] += dt * w[i];
    }
  }
}

Integrator::Integrator(AnyContactLaw law, BackgroundDamping damping, double dt, Box box,
                       double skin, Communicator& communicator)
    : law_(law),
      damping_(damping),
      dt_(dt),
      box_(box),
      neighbors_(skin),
      contacts_(ContactList(history_size(law))),
      communicator_(communicator) {}

PhaseTimer::Clock::time_point Integrator::refresh_neighbors(ParticleStore& particles,
                                                            bool force_rebuild) {
  auto t = PhaseTimer::now();
  const double moved2_here = neighbors_.max_displacement2(particles);
  t = timer_.charge(LoopPhase::neighbor, t);
  const double moved2 = communicator_.max_all(moved2_here);
  if (!force_rebuild) moved_since_build_ = std::sqrt(moved2);
  // The reduction and the halo update are one phase: one clock read fewer per step.
  if (force_rebuild || neighbors_.stale(moved2)) {
    // Entries travel and are matched by ids: edit() hands the history back first.
    ContactList& list = contacts_.edit();
    communicator_.migrate_and_rebuild_halo(particles, list);
    t = timer_.charge(LoopPhase::communication, t);
    neighbors_.build(particles, box_, list, &communicator_.binning());
    contacts_.replan(particles);
    return timer_.charge(LoopPhase::neighbor, t);
  }
  communicator_.update_halo(particles);
  return timer_.charge(LoopPhase::communication, t);
}

namespace {

// The history values [first, end) of the law's tangential part.
std::pair<std::size_t, std::size_t> tangential_history(const AnyContactLaw& law) {
  return std::visit(
      [](const auto& l) {
        using Law = std::decay_t<decltype(l)>;
        return std::pair<std::size_t, std::size_t>(Law::tangential_offset, Law::history_size);
      },
      law);
}

}  // namespace

void Integrator::initialize(ParticleStore& particles, ContactRecord* record) {
  if (contacts_.history_size() != history_size(law_))
    contacts_.adopt(ContactList(history_size(law_)));
  particles.shrink_to_fit();
  refresh_neighbors(particles, true);
  // The forces at t = 0 are evaluated, not integrated (physics.md 2): no time has passed,
  // so no tangential spring may move, not even a sliding one shortened to its limit. A
  // spring advanced here by v_t(0) dt would lead the motion by one step for the rest of
  // the run, a first-order error in dt. LAMMPS's setup pass does the same. The normal
  // part's history (Luding's maximum overlap) is a state, not an integral, and keeps the
  // t = 0 overlap.
  const auto [first, end] = tangential_history(law_);
  const std::size_t items = contacts_.plan().items();
  const auto& history = std::as_const(contacts_).results().history;
  const std::vector<double> springs(history.begin() + first * items, history.begin() + end * items);
  compute_forces(law_, damping_, 0.0, particles, contacts_, record);
  walls_.add_forces(particles, box_, 0.0, 0.0, false, communicator_);
  PairResults& results = contacts_.results();
  for (std::size_t k = first; k < end; ++k)
    for (std::size_t w = 0; w < items; ++w)
      results.history[k * items + w] =
          results.touching[w] != 0 ? springs[(k - first) * items + w] : 0.0;
  state_changes_ = 0;
}

void Integrator::resume(ParticleStore& particles, ContactList contacts, std::int64_t steps,
                        std::int64_t entry_state_changes) {
  contacts_.adopt(std::move(contacts));  // complete: nothing to hand back from
  particles.shrink_to_fit();
  refresh_neighbors(particles, true);
  steps_ = steps;
  state_changes_ = entry_state_changes;
}

void Integrator::step(ParticleStore& particles, ContactRecord* record) {
  kick(particles, 0.5 * dt_);
  walls_.kick(0.5 * dt_);
  drift(particles, dt_);
  const double time = static_cast<double>(steps_ + 1) * dt_;
  walls_.move(time, dt_);
  const auto t = refresh_neighbors(particles, false);
  state_changes_ += compute_forces(law_, damping_, dt_, particles, contacts_, record).state_changes;
  walls_.add_forces(particles, box_, dt_, time, true, communicator_);
  timer_.charge(LoopPhase::force, t);
  kick(particles, 0.5 * dt_);
  walls_.kick(0.5 * dt_);
  ++steps_;
}

}  // namespace granwave
