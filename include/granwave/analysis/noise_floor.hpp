#pragma once
// The noise floor of a wave record: how much each receiver moves before the pulse can have
// reached it, against the pulse's peak there. A packing that was not at rest when the source
// fired (docs/theory.md, "Relaxation") moves on its own; once that motion is a sizeable
// fraction of the signal, arrival times and speeds read from the record are not the pulse's.
#include <cstddef>
#include <span>
#include <vector>

namespace granwave {

// The fraction of the peak above which analyze warns.
inline constexpr double kNoiseFloorFraction = 0.01;

struct ReceiverNoise {
  int layer = 0;
  std::size_t quiet_samples = 0;  // samples before the earliest possible arrival
  double noise = 0.0;             // max |s - s(0)| over them
  double peak = 0.0;              // max |s - s(0)| over the whole record
  double ratio = 0.0;             // noise / peak (0 when the peak is 0)
};

struct NoiseFloor {
  std::vector<ReceiverNoise> receivers;  // those with at least two quiet samples
  int worst = -1;                        // index into receivers of the largest ratio, -1: none
  double worst_ratio() const { return worst < 0 ? 0.0 : receivers[worst].ratio; }
};

// `data` holds `samples` rows of `layers` values (row-major (t, l)), sample n at time
// n * interval after the source. Receiver k is layer receivers[k] at `distance[k]` from the
// source; nothing travels faster than `speed_bound`, so its samples with
// n * interval < distance / speed_bound are quiet unless the bar moved on its own. Values are
// taken relative to sample 0 (the state at excitation: a static stress is not motion).
NoiseFloor noise_floor(std::span<const double> data, std::size_t layers, std::size_t samples,
                       double interval, std::span<const int> receivers,
                       std::span<const double> distance, double speed_bound);

}  // namespace granwave
