#pragma once
// Velocity Verlet for translations and rotations. Velocity-dependent forces (dashpots,
// tangential springs, background damping) see the half-step velocities v(t + dt/2), as in
// LAMMPS's fix nve/sphere; documented in docs/theory.md.
#include <cstdint>
#include <utility>

#include "granwave/contact/laws.hpp"
#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/domain/box.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/integrate/contact_state.hpp"
#include "granwave/integrate/force_pass.hpp"
#include "granwave/integrate/phase_timer.hpp"
#include "granwave/integrate/walls.hpp"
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
  double skin() const { return neighbors_.skin(); }
  // The largest displacement of any particle (all ranks) since the neighbour build before
  // the last step, as the last step's staleness test saw it: at most skin/2 plus what the
  // last step moved, so a larger value says that one step moved a particle that far.
  double moved_since_build() const { return moved_since_build_; }
  // The pairs of the current neighbour list, each once (the self-monitor's overlaps).
  const PairPlan& pair_plan() const { return contacts_.plan(); }
  bool has_pair_plan() const { return contacts_.planned(); }
  // Contacts opened or closed since initialize(), summed over the owned side of each
  // entry (each contact change counts twice over all ranks).
  std::int64_t entry_state_changes() const { return state_changes_; }

  // Sets time back to zero (after relaxation, before the wave starts).
  void restart_clock() { steps_ = 0; }
  void set_damping(const BackgroundDamping& damping) { damping_ = damping; }
  // For minimisers that adapt the step (FIRE); velocities must be at a full step.
  void set_dt(double dt) { dt_ = dt; }
  const BackgroundDamping& damping() const { return damping_; }

  // The contact list with every entry's current history (the integrator owns it; see
  // integrate/contact_state.hpp). Ask again after a step: the history is handed back then.
  const ContactList& contacts() const { return contacts_.list(); }
  // Replaces the contact list (a packing file's saved contacts, in this rank's slab); the
  // next initialize() continues from its history.
  void adopt_contacts(ContactList contacts) { contacts_.adopt(std::move(contacts)); }

  // Builds halo and neighbour list and computes the forces at the current state, without
  // advancing any tangential spring (the t = 0 rule of physics.md 2).
  void initialize(ParticleStore& particles, ContactRecord* record);
  // Continues from a restored state (positions, velocities, forces and the contact list
  // of a checkpoint): rebuilds halo and neighbour list but, unlike initialize(), does not
  // recompute the forces, which would advance the tangential springs a second time.
  void resume(ParticleStore& particles, ContactList contacts, std::int64_t steps,
              std::int64_t entry_state_changes);
  // One step; `record` (may be null) receives the per-particle contact quantities of the
  // force pass at the end of the step.
  void step(ParticleStore& particles, ContactRecord* record);

  // The walls (none by default); they step with the particles, and their contact history
  // is in the particles' attached columns (set_walls sizes them).
  void set_walls(WallSet walls) { walls_ = std::move(walls); }
  WallSet& walls() { return walls_; }
  const WallSet& walls() const { return walls_; }

  // Wall time of this rank's force passes, neighbour work and halo exchanges since the
  // last reset; the caller charges its own phases (output) to it too.
  PhaseTimer& timer() { return timer_; }

 private:
  // Returns the clock read that ended its last phase (the force pass starts there).
  PhaseTimer::Clock::time_point refresh_neighbors(ParticleStore& particles, bool force_rebuild);

  AnyContactLaw law_;
  WallSet walls_;
  BackgroundDamping damping_;
  double dt_;
  Box box_;
  NeighborList neighbors_;
  ContactState contacts_;
  Communicator& communicator_;
  std::int64_t steps_ = 0;
  std::int64_t state_changes_ = 0;
  double moved_since_build_ = 0.0;
  PhaseTimer timer_;
};

}  // namespace granwave
