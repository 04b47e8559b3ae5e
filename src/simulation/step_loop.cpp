// The one step loop: every driver (run, relax, ensemble, modes) advances a Simulation
// through Simulation::advance, so that the order of force passes, recording and sampling
// is the same wherever a trajectory is computed.
#include "granwave/domain/debug_jitter.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

void Simulation::step(bool record) {
  debug_jitter();
  integrator_.step(packing_.particles, record ? &record_ : nullptr);
}

long Simulation::advance(long first, long last, const StepHooks& hooks) {
  // The step's staleness test reduced the displacement since the last neighbour build
  // over the ranks; beyond skin/2 (when the list is rebuilt) plus the monitor's one-step
  // bound, the last step alone moved a particle that far: check now, not K steps later.
  const double moved_far = 0.5 * integrator_.skin() + monitor_.limits().step_bound();
  long s = first;
  for (; last < 0 || s <= last; ++s) {
    const bool recorded = hooks.records(s);
    step(recorded);
    if (s % RunMonitor::kCheckEvery == 0 || integrator_.moved_since_build() > moved_far)
      check_state(s);
    if (hooks.after && !hooks.after(s, recorded)) return s;
  }
  return s - 1;
}

void Simulation::advance_sampled(const std::function<void()>& on_sample) {
  const long per_sample = time_step_.steps_per_sample;
  advance(1, time_step_.steps,
          {[&](long s) { return s % per_sample == 0; },
           [&](long, bool recorded) {
             if (recorded) on_sample();
             return true;
           }});
}

}  // namespace granwave
