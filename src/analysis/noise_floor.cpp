#include "granwave/analysis/noise_floor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace granwave {

namespace {

// A single quiet sample is sample 0 itself, which is the reference: nothing to judge.
constexpr std::size_t kFewestQuietSamples = 2;

ReceiverNoise receiver_noise(std::span<const double> data, std::size_t layers, std::size_t samples,
                             std::size_t layer, std::size_t quiet) {
  ReceiverNoise out;
  out.layer = static_cast<int>(layer);
  out.quiet_samples = quiet;
  const double reference = data[layer];
  for (std::size_t n = 0; n < samples; ++n) {
    const double moved = std::abs(data[n * layers + layer] - reference);
    out.peak = std::max(out.peak, moved);
    if (n < quiet) out.noise = std::max(out.noise, moved);
  }
  out.ratio = out.peak > 0.0 ? out.noise / out.peak : 0.0;
  return out;
}

}  // namespace

NoiseFloor noise_floor(std::span<const double> data, std::size_t layers, std::size_t samples,
                       double interval, std::span<const int> receivers,
                       std::span<const double> distance, double speed_bound) {
  if (receivers.size() != distance.size())
    throw std::invalid_argument("noise_floor: one distance per receiver");
  if (data.size() < layers * samples)
    throw std::invalid_argument("noise_floor: fewer values than samples x layers");
  NoiseFloor out;
  if (!(interval > 0.0) || !(speed_bound > 0.0)) return out;
  for (std::size_t k = 0; k < receivers.size(); ++k) {
    if (receivers[k] < 0 || static_cast<std::size_t>(receivers[k]) >= layers)
      throw std::invalid_argument("noise_floor: receiver layer outside the record");
    // Samples n with n * interval < earliest arrival.
    const double earliest = std::abs(distance[k]) / speed_bound;
    const auto quiet = std::min(samples, static_cast<std::size_t>(std::ceil(earliest / interval)));
    if (quiet < kFewestQuietSamples) continue;
    out.receivers.push_back(
        receiver_noise(data, layers, samples, static_cast<std::size_t>(receivers[k]), quiet));
    const auto index = static_cast<int>(out.receivers.size()) - 1;
    if (out.worst < 0 || out.receivers[index].ratio > out.receivers[out.worst].ratio)
      out.worst = index;
  }
  return out;
}

}  // namespace granwave
