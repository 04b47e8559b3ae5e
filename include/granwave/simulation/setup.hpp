#pragma once
// Turning a validated Input into the engine's objects.
#include "granwave/config/input.hpp"
#include "granwave/contact/laws.hpp"
#include "granwave/packing/fcc_bar.hpp"

namespace granwave {

AnyContactLaw make_contact_law(const ContactInput& contact);

// Normal stiffness that sets the time step: k_n (linear), the Hertz tangent stiffness
// at `typical_overlap`, or k2 (luding).
double stiffest_normal_stiffness(const ContactInput& contact, double typical_overlap);

// Duration of a two-particle collision with reduced mass `reduced_mass` under the linear
// law with stiffness k and dashpot gamma_n: pi / sqrt(k/m - (gamma_n/2m)^2).
double contact_duration(double k, double gamma_n, double reduced_mass);

struct TimeStepChoice {
  double dt = 0.0;
  double contact_duration = 0.0;
  long steps_per_sample = 1;
  long steps = 0;
};

// dt from the input, or t_c/50 rounded down so that it divides output.interval. Throws
// InputError when dt > t_c/10 (unless run.allow_large_dt) or when output.interval is not
// a whole number of steps.
TimeStepChoice choose_time_step(const Input& input, double smallest_mass);

// Refuses (InputError) what the parser accepts but this version cannot run yet.
void check_available(const Input& input);

Packing build_packing(const Input& input);

}  // namespace granwave
