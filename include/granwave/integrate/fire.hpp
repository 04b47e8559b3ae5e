#pragma once
// FIRE, the fast inertial relaxation engine (Bitzek et al., PRL 97, 170201, 2006): velocity
// Verlet whose velocities are steered towards the force and stopped whenever the power
// F.v turns negative, with a time step that grows while the descent goes well. It finds a
// static state of a frictionless packing in far fewer steps than damped dynamics. Only
// translations are steered; without friction there are no torques.
#include <cstdint>

#include "granwave/core/particles.hpp"
#include "granwave/domain/communicator.hpp"

namespace granwave {

struct FireParameters {
  double dt_max_factor = 10.0;  // dt_max = factor * the initial dt
  double f_inc = 1.1;
  double f_dec = 0.5;
  double alpha_start = 0.1;
  double f_alpha = 0.99;
  int n_min = 5;  // steps with F.v > 0 before dt may grow
};

class FireMinimizer {
 public:
  FireMinimizer(double dt, FireParameters parameters = {});

  // After a full velocity-Verlet step (velocities and forces at the same time): the FIRE
  // update of the owned mobile particles' velocities. Global sums go through layer_sums,
  // so that the result is the same on any number of ranks. Returns the next step's dt.
  double update(ParticleStore& particles, Communicator& communicator, int n_layers);

  double dt() const { return dt_; }
  // Steps since the velocities were last stopped (or since the start).
  std::int64_t steps_since_stop() const { return since_stop_; }
  std::int64_t stops() const { return stops_; }

 private:
  FireParameters par_;
  double dt_, dt_max_, alpha_;
  std::int64_t positive_ = 0, since_stop_ = 0, stops_ = 0;
};

}  // namespace granwave
