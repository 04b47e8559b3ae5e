#pragma once
// The force pass as the plain loop it stands for, without a pair plan: every list entry
// evaluates its pair in canonical orientation (lower global id first) from its own copy of
// the history, and every owned particle sums its entries in partner-id order. Each pair is
// evaluated once per entry, so it is slow, and obviously right: the fast pass
// (force_pass.hpp) must give the same bits for every law, which
// tests/integrate/reference_force_pass_test.cpp checks step after step.
#include "granwave/contact/laws.hpp"
#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/integrate/force_pass.hpp"

namespace granwave {

// What compute_forces() computes, the new history left in the list's entries.
ForcePassStats reference_forces(const AnyContactLaw& law, const BackgroundDamping& damping,
                                double dt, ParticleStore& particles, ContactList& contacts,
                                ContactRecord* record = nullptr);

}  // namespace granwave
