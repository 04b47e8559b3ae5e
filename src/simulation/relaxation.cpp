// Relaxation of a Simulation's packing to a static state (physics.md section 5): damped
// dynamics, as in the thesis, or the FIRE minimiser, until E_kin / E_pot falls below
// relax.ekin_epot_ratio and, when relax.force_residual > 0, the force residual
// (granwave/integrate/force_residual.hpp) below it too. The outcome is kept (relax_record)
// and goes to the run file.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "granwave/build_info.hpp"
#include "granwave/integrate/fire.hpp"
#include "granwave/integrate/force_residual.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

namespace {
// E_kin / E_pot needs a recording force pass; checking every step would cost a probe pass
// per step for nothing.
constexpr long kCheckEvery = 50;
}  // namespace

const RelaxRecord& Simulation::relax() {
  if (relaxed_ || !input_.relax.enabled) return relax_;
  relaxed_ = true;
  monitor_.start("relaxation");
  const auto start = relax_start_ = std::chrono::steady_clock::now();
  RelaxRecord outcome;
  outcome.method = input_.relax.method;
  outcome.converged = false;
  outcome.ekin_epot_target = input_.relax.ekin_epot_ratio;
  outcome.force_residual_target = input_.relax.force_residual;
  // Wall schedules and pressure ramps start with the run, not with the relaxation.
  integrator_.walls().set_clock_running(false);
  if (input_.relax.method == "fire")
    relax_fire(outcome);
  else
    relax_damped(outcome);
  outcome.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  integrator_.walls().set_clock_running(true);
  relax_ = outcome;
  from_rest_ = true;
  if (relax_progress_)
    relax_progress_({outcome.steps, outcome.time, input_.relax.max_time, outcome.ratio,
                     input_.relax.ekin_epot_ratio, outcome.wall_seconds, &relax_,
                     outcome.force_residual, outcome.force_residual_target});
  return relax_;
}

bool Simulation::check_relaxed(RelaxRecord& outcome, long step, double time) {
  const Sample& now = sample();
  outcome.ekin = now.global(kGlobalEkin);
  outcome.epot = now.global(kGlobalEpot);
  outcome.ratio = outcome.epot > 0.0 ? outcome.ekin / outcome.epot : 0.0;
  outcome.coordination_number = now.global(kCoordination);
  outcome.n_contacts = static_cast<std::int64_t>(now.global(kContacts));
  // Every rank computes the residual (a collective) at every check, used or not, so that the
  // file records it; all ranks get the same bits, so they agree on the outcome.
  const ForceResidual residual =
      force_residual(packing_.particles, record_, integrator_.damping(), communicator_);
  outcome.force_residual = std::max(residual.force, residual.torque);
  outcome.torque_residual = residual.torque;
  outcome.mean_contact_force = residual.mean_force;
  if (relax_progress_) {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - relax_start_).count();
    relax_progress_({step, time, input_.relax.max_time, outcome.ratio, input_.relax.ekin_epot_ratio,
                     wall, nullptr, outcome.force_residual, outcome.force_residual_target});
  }
  const double target = input_.relax.force_residual;
  const bool forces_balance = target == 0.0 || outcome.force_residual < target;
  return outcome.ratio < input_.relax.ekin_epot_ratio && forces_balance;
}

void Simulation::relax_damped(RelaxRecord& outcome) {
  ParticleStore& p = packing_.particles;
  const BackgroundDamping wave_damping = integrator_.damping();
  integrator_.set_damping(
      {input_.relax.gamma_b, input_.relax.gamma_br.value_or(wave_damping.gamma_br)});
  integrator_.initialize(p, &record_);
  const long max_steps = std::lround(input_.relax.max_time / integrator_.dt());
  outcome.steps = advance(1, max_steps,
                          {[&](long s) { return s % kCheckEvery == 0 || s == max_steps; },
                           [&](long s, bool checked) {
                             outcome.converged =
                                 checked && check_relaxed(outcome, s, s * integrator_.dt());
                             return !outcome.converged;
                           }});
  outcome.time = outcome.steps * integrator_.dt();
  integrator_.set_damping(wave_damping);
}

void Simulation::relax_fire(RelaxRecord& outcome) {
  ParticleStore& p = packing_.particles;
  const double dt = integrator_.dt();
  FireMinimizer fire(dt);
  integrator_.initialize(p, &record_);
  double elapsed = 0.0;
  bool last = false, judge = false;
  outcome.steps = advance(1, -1,
                          {[&](long s) {
                             last = elapsed + integrator_.dt() >= input_.relax.max_time;
                             // A check right after FIRE stopped the particles would see E_kin = 0
                             // whatever the forces: judge only states that have moved freely for a
                             // while.
                             judge = s % kCheckEvery == 0 && fire.steps_since_stop() >= kCheckEvery;
                             elapsed += integrator_.dt();
                             return judge || last;
                           },
                           [&](long s, bool checked) {
                             outcome.converged =
                                 checked && check_relaxed(outcome, s, elapsed) && judge;
                             if (outcome.converged || last) return false;
                             integrator_.set_dt(fire.update(p, communicator_, packing_.n_layers));
                             return true;
                           }});
  outcome.time = elapsed;
  integrator_.set_dt(dt);
}

PackingFileRecord Simulation::packing_file_record() {
  PackingFileRecord out;
  out.granwave_version = GRANWAVE_VERSION;
  out.input_toml = input_.toml_text;
  out.n_layers = packing_.n_layers;
  out.layer_spacing = packing_.layer_spacing;
  for (int d = 0; d < 3; ++d) {
    out.box_lo[d] = packing_.box.lo[d];
    out.box_hi[d] = packing_.box.hi[d];
  }
  out.periodic = packing_.box.periodic;
  out.layer_z = packing_.layer_z;
  out.relax = relax_;
  out.state = checkpoint_record(0, 0);
  return out;
}

}  // namespace granwave
