#pragma once
// The self-monitor of a run (docs/theory.md, "The run's self-monitor"): non-finite
// particle state, overlaps far beyond what a contact law describes, a step that moved a
// particle through its neighbours, and total energy growing beyond the bound of a bar
// that only dampers and the source's work can change. The checks are plain reductions
// over this rank's particles and pairs; one small collective makes every rank take the
// same decision, and a breach ends the stage with RunStopped (exit status 1).
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "granwave/config/input.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/integrate/pair_plan.hpp"

namespace granwave {

// What breached, in order of precedence (a non-finite value explains everything after it).
enum class MonitorQuantity : int {
  none = 0,
  position,          // non-finite
  velocity,          // non-finite
  angular_velocity,  // non-finite
  force,             // non-finite
  torque,            // non-finite
  energy,            // non-finite, or above the energy bound
  step_displacement,
  overlap,
};

struct MonitorBreach {
  MonitorQuantity quantity = MonitorQuantity::none;
  std::int64_t particle = -1;  // global id; -1 for the whole bar (energy)
  std::int64_t partner = -1;   // the other particle of an overlap
  double value = 0.0, bound = 0.0;
  explicit operator bool() const { return quantity != MonitorQuantity::none; }
};

struct MonitorLimits {
  double energy_tolerance = 0.1;  // E <= (1 + tol) E_0 + floor
  double energy_floor = 1e-20;    // [J], for a bar at rest (E_0 = 0)
  double overlap_fraction = 0.1;  // of the smaller radius of the pair
  double step_fraction = 0.1;     // of the smallest radius, moved in one step
  double min_radius = 0.0;        // [m], of the bar
  double step_bound() const { return step_fraction * min_radius; }
};

// The limits for the input's contact law (Luding's plastic overlaps may be larger) in a
// bar whose smallest radius is `min_radius`.
MonitorLimits monitor_limits(const Input& input, double min_radius);

// This rank's worst breach of the state checks: the owned particles' non-finite values,
// then the distance |v| dt an owned particle covers in a step of `dt`, then the largest
// overlap of the plan's pairs (null: none); the smallest global id among equals. No
// communication.
MonitorBreach check_particles(const ParticleStore& particles, const PairPlan* pairs, double dt,
                              const MonitorLimits& limits);
// The total energy against the bound of a start at energy e0.
MonitorBreach check_energy(double energy, double e0, const MonitorLimits& limits);
// The first of `breaches` in the order agree_on_breach applies.
MonitorBreach first_breach(std::span<const MonitorBreach> breaches);
// Collective: the breach every rank takes, the first in precedence over the ranks' local
// ones, then the smallest particle id (all ranks the same bits at any rank count).
MonitorBreach agree_on_breach(Communicator& communicator, const MonitorBreach& local);
// "<quantity> of particle <id> = <value> exceeds <bound>" and the like.
std::string breach_text(const MonitorBreach& breach);

// A stage stopped by the monitor; thrown alike on every rank.
class RunStopped : public std::runtime_error {
 public:
  // `stage` is "run" or "relaxation".
  RunStopped(const std::string& stage, long step, double time, const MonitorBreach& breach);
  // "run stopped at step S (t = T s)" and the breach: the two halves of the message.
  const std::string& headline() const { return headline_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string headline_, detail_;
};

// When to check: the stage's energy reference and the check interval between samples.
class RunMonitor {
 public:
  // The particles and the overlaps of all pairs are checked every kCheckEvery steps (a
  // check costs about a third of a step: docs/theory.md), the energy at every sample.
  static constexpr long kCheckEvery = 100;

  explicit RunMonitor(const MonitorLimits& limits) : limits_(limits) {}
  const MonitorLimits& limits() const { return limits_; }
  // A new stage (the relaxation, the wave from t = 0, a resumed run): the next sample's
  // energy becomes the reference E_0.
  void start(std::string stage) {
    stage_ = std::move(stage);
    has_e0_ = false;
  }
  // A resumed stage: the reference its first run took, if it had taken one.
  void resume(std::string stage, std::optional<double> e0) {
    stage_ = std::move(stage);
    has_e0_ = e0.has_value();
    e0_ = e0.value_or(0.0);
  }
  // E_0, once taken (saved with checkpoints).
  std::optional<double> reference() const {
    return has_e0_ ? std::optional<double>(e0_) : std::nullopt;
  }
  const std::string& stage() const { return stage_; }
  // The energy of a sample (the same on every rank): the first one after start() is the
  // reference, the others are checked against it.
  MonitorBreach energy(double energy);
  [[noreturn]] void stop(long step, double time, const MonitorBreach& breach) const {
    throw RunStopped(stage_, step, time, breach);
  }

 private:
  MonitorLimits limits_;
  std::string stage_ = "run";
  double e0_ = 0.0;
  bool has_e0_ = false;
};

}  // namespace granwave
