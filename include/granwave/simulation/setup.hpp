#pragma once
// Turning a validated Input into the engine's objects.
#include <string>

#include "granwave/config/input.hpp"
#include "granwave/contact/laws.hpp"
#include "granwave/contact/registry.hpp"
#include "granwave/domain/slab_decomposition.hpp"
#include "granwave/packing/fcc_bar.hpp"

namespace granwave {

// The registry's entry for contact.normal (std::invalid_argument if none has that name).
const NormalLawEntry& normal_law_of(const ContactInput& contact);

// The registered law the input chooses: its normal part by name, its tangential part by
// the parameters, and the lever arm.
AnyContactLaw make_contact_law(const ContactInput& contact);

struct TimeStepChoice {
  double dt = 0.0;
  double contact_duration = 0.0;
  long steps_per_sample = 1;
  long steps = 0;
  std::string warning;  // set when run.allow_large_dt let a too-large dt through
};

// dt from the input, or the smaller of t_c/50 and the damping limit, rounded down so that
// it divides output.interval. Throws InputError when dt > t_c/10 or beyond the damping
// limit (both unless run.allow_large_dt, then `warning` says so), when output.interval is
// not a whole number of steps, or when the run would need absurdly many steps.
TimeStepChoice choose_time_step(const Input& input, double smallest_mass);

// Refuses (InputError) what the parser accepts but this version cannot run yet.
void check_available(const Input& input);

// Refuses (InputError naming packing.nx, .ny or .layers) a periodic side of `box` shorter
// than twice the interaction range 2 largest_radius + skin; `hint` ends the message.
void check_periodic_lengths(const Input& input, const Box& box, double largest_radius,
                            const std::string& hint);

// The layers rank `rank` of `ranks` owns of a lattice of frame.n_layers layers of nx x ny
// particles each (an FCC bar, a loose lattice). Throws InputError naming packing.layers
// when there are more ranks than layers.
Slab layer_share(const Input& input, const Packing& frame, int rank, int ranks);

// The whole packing the input asks for (an FCC bar, or the packing file's).
Packing build_packing(const Input& input);
// What rank `rank` of `ranks` builds of it: the layers of its slab (SlabDecomposition,
// balanced by particle count) of an FCC bar or a loose lattice, so that no rank holds the
// whole packing; the whole
// packing of a file (for one-process tools: Simulation reads only its slab's rows of a
// packing file, read_packing_share in granwave/simulation/slab_reading.hpp).
Packing build_packing_share(const Input& input, int rank, int ranks);

}  // namespace granwave
