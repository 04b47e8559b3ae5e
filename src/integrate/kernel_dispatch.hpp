#pragma once
// The entry into the force pass's loops (force_pass_kernels.cpp), which runs the copy
// compiled for the best SIMD target the CPU has (or the one GRANWAVE_SIMD allows:
// granwave/integrate/simd_target.hpp).
#include <cstdint>

#include "granwave/contact/laws.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/integrate/force_pass.hpp"
#include "granwave/integrate/pair_plan.hpp"

namespace granwave::detail {

// Highway's bit of the SIMD target whose copy dispatch_contact_forces runs now.
std::int64_t dispatched_simd_target();

// Both loops of the force pass over `plan`: pair evaluations, then the gather into the
// owned particles' forces and torques (and `record`'s columns, if given).
ForcePassStats dispatch_contact_forces(const AnyContactLaw& law, double dt, ParticleStore& p,
                                       const PairPlan& plan, PairResults& r, ContactRecord* record);

}  // namespace granwave::detail
