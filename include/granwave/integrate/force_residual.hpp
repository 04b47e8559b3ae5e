#pragma once
// How far a packing is from rest, measured by the forces (physics.md section 5, docs/theory.md
// "Relaxation"): the largest net contact force on a mobile particle, and the largest net
// contact torque divided by the particle's radius, both relative to the mean normal contact
// force. At rest every mobile particle's contact forces balance: both go to zero, while
// E_kin / E_pot can be small for a packing that still creeps (an overdamped mode carries its
// energy as strain, not motion). For a particle held by springs of stiffness ~k_n,
// |F_i| / f_mean is its distance from equilibrium in units of the mean overlap.
#include "granwave/core/particles.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/integrate/force_pass.hpp"

namespace granwave {

struct ForceResidual {
  double force = 0.0;       // max over mobile i of |F_i| / f_mean
  double torque = 0.0;      // max over mobile i of |T_i| / (a_i f_mean)
  double mean_force = 0.0;  // f_mean [N]; 0 without contacts (then both ratios are 0)
};

// The residual after a recording force pass: p.f and p.t hold the contact forces minus the
// background damping `damping`, which is added back (the damping vanishes at rest, whatever
// the state). f_mean is the lever-arm-weighted mean normal force
// sum_c f_n,c (a'_lo + a'_hi) / sum_c (a_lo + a_hi), from the record's moments (the trace of
// sum_c (x_c - r_i) (x) f_c is -a'_i f_n per contact) and contact counts. Collective: the
// maxima are exact, the sums exact (ExactSum words summed as integers), so the result is
// the same bits on any number of ranks and every rank gets it.
ForceResidual force_residual(const ParticleStore& particles, const ContactRecord& record,
                             const BackgroundDamping& damping, Communicator& communicator);

}  // namespace granwave
