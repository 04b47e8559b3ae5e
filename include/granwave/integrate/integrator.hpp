#pragma once
// Velocity Verlet for translations and rotations. Velocity-dependent forces (dashpots,
// tangential springs, background damping) see the half-step velocities v(t + dt/2), as in
// LAMMPS's fix nve/sphere; documented in docs/theory.md.
#include <cstdint>

#include "granwave/contact/laws.hpp"
#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/domain/box.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/integrate/force_pass.hpp"
#include "granwave/neighbor/neighbor_list.hpp"

namespace granwave {

// v += dt/2 F/m and w += dt/2 T/I for owned particles (fixed ones have zero inverse mass).
void kick(ParticleStore& particles, double half_dt);
// r += dt v and phi += dt w for owned particles.
void drift(ParticleStore& particles, double dt);

class Integrator {
 public:
  Integrator(AnyContactLaw law, BackgroundDamping damping, double dt, Box box, double skin,
             Communicator& communicator);

  double dt() const { return dt_; }
  std::int64_t steps() const { return steps_; }
  const Box& box() const { return box_; }
  const AnyContactLaw& law() const { return law_; }
  std::size_t neighbor_builds() const { return neighbors_.builds(); }
  // Contacts opened or closed since initialize(), summed over the owned side of each
  // entry (each contact change counts twice over all ranks).
  std::int64_t entry_state_changes() const { return state_changes_; }

  // Sets time back to zero (after relaxation, before the wave starts).
  void restart_clock() { steps_ = 0; }
  void set_damping(const BackgroundDamping& damping) { damping_ = damping; }
  // For minimisers that adapt the step (FIRE); velocities must be at a full step.
  void set_dt(double dt) { dt_ = dt; }
  const BackgroundDamping& damping() const { return damping_; }

  // Builds halo and neighbour list and computes the forces at the current state, without
  // advancing any tangential spring (the t = 0 rule of physics.md 2).
  void initialize(ParticleStore& particles, ContactList& contacts, ContactRecord* record);
  // Continues from a restored state (positions, velocities, forces and contact history
  // of a checkpoint): rebuilds halo and neighbour list but, unlike initialize(), does not
  // recompute the forces, which would advance the tangential springs a second time.
  void resume(ParticleStore& particles, ContactList& contacts, std::int64_t steps,
              std::int64_t entry_state_changes);
  // One step; `record` (may be null) receives the per-particle contact quantities of the
  // force pass at the end of the step.
  void step(ParticleStore& particles, ContactList& contacts, ContactRecord* record);

 private:
  void refresh_neighbors(ParticleStore& particles, ContactList& contacts, bool force_rebuild);
  ForcePassStats forces(ParticleStore& particles, ContactList& contacts, ContactRecord* record);

 public:
  // Brings every contact-list entry's history up to date (before checkpoints and
  // anything else that reads the list's history).
  void sync_history(ContactList& contacts) const { store_history(plan_, results_, contacts); }

 private:
  AnyContactLaw law_;
  BackgroundDamping damping_;
  double dt_;
  Box box_;
  NeighborList neighbors_;
  PairPlan plan_;
  PairResults results_;
  Communicator& communicator_;
  std::int64_t steps_ = 0;
  std::int64_t state_changes_ = 0;
};

}  // namespace granwave
