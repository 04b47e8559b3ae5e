#pragma once
// The force pass: every contact of the pair plan evaluated once, then the contact forces
// and torques of every owned particle summed over its partners in increasing global id
// (a fixed, decomposition-independent order), then background damping. One std::visit
// per pass selects the law's instantiation.
#include <array>
#include <cstdint>
#include <vector>

#include "granwave/contact/laws.hpp"
#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/core/staggered_allocator.hpp"
#include "granwave/integrate/pair_plan.hpp"

namespace granwave {

struct BackgroundDamping {
  double gamma_b = 0.0;   // F -= gamma_b v
  double gamma_br = 0.0;  // T -= gamma_br a^2 w
};

// Per-particle quantities that only probes need; filled on recording passes.
struct ContactRecord {
  std::vector<double> energy;                 // half of each contact's elastic energy
  std::array<std::vector<double>, 6> moment;  // sum_c (x_c - r_i)_a f_b: xx yy zz xz yz xy
  std::vector<std::int32_t> contacts;         // touching partners
  void resize(std::size_t n);
};

// Results of the pair evaluations of one pass, kept between passes to avoid allocation.
// Columns "per side" hold the lo values of all items, then the hi values (index
// items + w), so that each list entry reads its own (PairPlan::item_of_entry).
struct PairResults {
  // Columns read at the same index in one loop: staggered, so that they do not evict
  // each other from the caches.
  template <class T>
  using Column = StaggeredColumn<T>;
  Column<double> fx, fy, fz;  // force on lo (hi's is its exact negative)
  Column<double> torque[3];   // per side (tangential laws)
  // Contact state of each item after the last pass (0 or 1; 64-bit, see PairPlan::lo).
  Column<std::uint64_t> touching;
  // The items' contact history while the plan lasts, one column per history value
  // (value k of item w at k * items + w), so that consecutive items are consecutive in
  // memory. Owned by ContactState, which hands it back to the list entries.
  Column<double> history;
  // Recording passes: half of each contact's energy, the normal and each side's lever
  // arm -a', from which the gather forms the moments -a' n_a f_b.
  Column<double> half_energy;
  Column<double> normal[3];
  Column<double> lever_lo, lever_hi;
};

struct ForcePassStats {
  std::int64_t state_changes = 0;  // owned entries whose contact opened or closed
};

class ContactState;

// F -= gamma_b v and T -= gamma_br a^2 w on the owned particles: the last stage of a pass.
void apply_background_damping(const BackgroundDamping& damping, ParticleStore& particles);

// The pass over the plan of `contacts`, whose item columns then hold the new history.
ForcePassStats compute_forces(const AnyContactLaw& law, const BackgroundDamping& damping, double dt,
                              ParticleStore& particles, ContactState& contacts,
                              ContactRecord* record = nullptr);

// Convenience for tests and one-off evaluations: plans the pairs itself, and leaves the
// new history in the list.
ForcePassStats compute_forces(const AnyContactLaw& law, const BackgroundDamping& damping, double dt,
                              ParticleStore& particles, ContactList& contacts,
                              ContactRecord* record = nullptr);

}  // namespace granwave
