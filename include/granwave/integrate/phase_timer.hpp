#pragma once
// Wall time per phase of the step loop (the timing breakdown of docs/user-guide.md "Logs
// and timings"), on this rank. A phase is charged from a clock read at its start to one at
// its end, so a step costs a handful of steady_clock reads (tens of nanoseconds each,
// measured in docs/performance.md) and nothing else; whatever is not charged to a phase
// is "other" (kicks and drifts, hooks, the rest).
#include <array>
#include <chrono>
#include <cstddef>

namespace granwave {

enum class LoopPhase : std::size_t { force, neighbor, communication, output };
inline constexpr std::size_t kLoopPhaseCount = 4;
// The names stored in /perf/timing/phase, in LoopPhase order.
inline constexpr std::array<const char*, kLoopPhaseCount> kLoopPhaseNames = {
    "force", "neighbor", "communication", "output"};

class PhaseTimer {
 public:
  using Clock = std::chrono::steady_clock;

  static Clock::time_point now() { return Clock::now(); }
  // Charges the time since `since` to `phase`; returns the clock read, which starts the
  // next phase.
  Clock::time_point charge(LoopPhase phase, Clock::time_point since) {
    const Clock::time_point t = Clock::now();
    seconds_[static_cast<std::size_t>(phase)] += std::chrono::duration<double>(t - since).count();
    return t;
  }
  void reset() { seconds_ = {}; }
  const std::array<double, kLoopPhaseCount>& seconds() const { return seconds_; }

 private:
  std::array<double, kLoopPhaseCount> seconds_{};
};

}  // namespace granwave
