#pragma once
// Planar walls bounding the packing (thesis 4.2's tablets): fixed, moved on a schedule, or
// driven by a target pressure against the particles' force (a wall with a mass). Every
// rank holds every wall and evaluates its own particles against them; the force on each
// wall is an exact sum over all particles (core/exact_sum.hpp), so the walls move alike
// on every rank and on any number of ranks. Each wall contact's history (the law's, per
// particle and wall) lives in the particle store's attached columns and travels with the
// particle.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "granwave/contact/laws.hpp"
#include "granwave/core/exact_sum.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/domain/box.hpp"
#include "granwave/domain/communicator.hpp"

namespace granwave {

enum class WallControl {
  fixed,         // stays where it is
  pressure,      // m a = p(t) A - (force of the particles) - damping v
  cosine_step,   // moves inward by A (1 - cos(pi s / T)) / 2 over T, then holds
  cosine_pulse,  // moves inward by A (1 - cos(2 pi s / T)) / 2 for one period T (a source)
};

struct WallSpec {
  std::string name;  // "x_lower", ..., "z_upper"
  int axis = 2;
  bool upper = false;  // normal -axis (into the packing), else +axis
  WallControl control = WallControl::fixed;
  double position = 0.0;  // at t = 0, along the axis
  // pressure: target from `start`, then a co-sinusoidal ramp to pressure_final over
  // ramp_time (ramp_time 0: constant).
  double pressure = 0.0, pressure_final = 0.0, ramp_time = 0.0;
  double mass = 0.0, damping = 0.0;
  double amplitude = 0.0, period = 0.0;  // cosine_step and cosine_pulse (inward)
  double start = 0.0;                    // schedules and ramps start here [s]
  AnyContactLaw law;

  double sign() const { return upper ? -1.0 : 1.0; }  // the inward normal's sign
};

// What a wall is doing; the same on every rank.
struct WallState {
  double position = 0.0, velocity = 0.0;       // along the axis
  double acceleration = 0.0;                   // along the axis (pressure walls)
  std::array<double, 3> force{0.0, 0.0, 0.0};  // exerted on the wall by the particles
  double area = 0.0;                           // over which its stress is averaged
  std::int64_t contacts = 0;                   // particles touching it
  double contact_energy = 0.0;                 // elastic energy in its contacts
  double target_pressure = 0.0;                // pressure walls: p(t); 0 otherwise
};

class WallSet {
 public:
  WallSet() = default;
  explicit WallSet(std::vector<WallSpec> specs);

  bool empty() const { return specs_.empty(); }
  std::size_t size() const { return specs_.size(); }
  const WallSpec& spec(std::size_t w) const { return specs_[w]; }
  const WallState& state(std::size_t w) const { return states_[w]; }
  // Normal stress on wall w (the particles' push over its area), compressive positive.
  double stress(std::size_t w) const;
  // History values per particle: every wall law's, wall after wall.
  std::size_t history_columns() const { return history_offsets_.back(); }
  std::size_t history_offset(std::size_t w) const { return history_offsets_[w]; }

  // Walls follow their schedules only while the clock runs (not during a relaxation,
  // which holds every schedule and ramp at its t = 0 value).
  void set_clock_running(bool running) { clock_running_ = running; }

  // Velocity Verlet halves for pressure walls: v += a dt/2.
  void kick(double half_dt);
  // The walls' positions at `time` (the end of a step of length dt): pressure walls
  // drift, scheduled walls take their scheduled position (velocity: the step's mean).
  void move(double time, double dt);
  // Evaluates every owned particle against every wall, adds the forces and torques to
  // the particles, and sums the walls' forces over all ranks (collective). With
  // `advance_tangential` false (the t = 0 evaluation) no tangential spring moves.
  void add_forces(ParticleStore& particles, const Box& box, double dt, double time,
                  bool advance_tangential, Communicator& communicator);

  // The work the walls have done on the particles so far (positive: energy put in), for
  // the energy monitor: a pressed or moved packing gains energy from its walls.
  double work() const { return work_; }
  // The elastic energy held in all wall contacts now.
  double contact_energy() const {
    double sum = 0.0;
    for (const WallState& s : states_) sum += s.contact_energy;
    return sum;
  }

  // The state to save and restore (checkpoints, packing files): per wall position,
  // velocity, acceleration; then the work done.
  std::vector<double> saved_state() const;
  void restore_state(std::span<const double> saved);
  void restore_wall(std::size_t w, double position, double velocity, double acceleration);
  // The walls' names, comma-separated (the saved state's order).
  std::string names() const;
  static constexpr std::size_t kSavedPerWall = 3;
  std::size_t saved_size() const { return kSavedPerWall * specs_.size() + 1; }

 private:
  double scheduled_offset(const WallSpec& s, double time) const;
  double target_pressure(const WallSpec& s, double time) const;
  double area_of(std::size_t w, const Box& box) const;

  std::vector<WallSpec> specs_;
  std::vector<WallState> states_;
  std::vector<std::size_t> history_offsets_{0};
  bool clock_running_ = true;
  double work_ = 0.0;
  // add_forces' per-wall exact sums (force x, y, z, contact energy) and their words for
  // the one Allreduce, kept between steps.
  static constexpr std::size_t kWallSums = 4;
  std::vector<std::array<ExactSum, kWallSums>> force_sums_;
  std::vector<std::int64_t> reduction_words_;
};

}  // namespace granwave
