#include "granwave/analysis/wall_pulse.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "granwave/analysis/spectrum.hpp"

namespace granwave {
namespace {

std::vector<double> change_from_start(std::span<const double> signal) {
  std::vector<double> out(signal.begin(), signal.end());
  const double start = out.front();
  for (double& x : out) x -= start;
  return out;
}

double speed(double distance, double source_time, double receiver_time) {
  const double delay = receiver_time - source_time;
  return std::isfinite(delay) && delay > 0.0 ? distance / delay
                                             : std::numeric_limits<double>::quiet_NaN();
}

double main_frequency(const std::vector<double>& power, const std::vector<double>& frequency) {
  // Above the zero bin: a pulse's mean offset is no frequency of it.
  std::size_t best = 1;
  for (std::size_t b = 1; b < power.size(); ++b)
    if (power[b] > power[best]) best = b;
  return power.size() > 1 ? frequency[best] : 0.0;
}

}  // namespace

WallPulse analyze_wall_pulse(std::span<const double> source, std::span<const double> receiver,
                             double sample_interval, double distance) {
  if (source.size() != receiver.size() || source.size() < 4)
    throw std::invalid_argument("wall pulse: source and receiver need the same >= 4 samples");
  WallPulse out;
  out.distance = distance;
  const std::vector<double> s = change_from_start(source);
  const std::vector<double> r = change_from_start(receiver);
  out.source = arrival_of(s, sample_interval);
  out.receiver = arrival_of(r, sample_interval);
  out.v_5 = speed(distance, out.source.time_5, out.receiver.time_5);
  out.v_10 = speed(distance, out.source.time_10, out.receiver.time_10);
  out.v_peak = speed(distance, out.source.peak_time, out.receiver.peak_time);
  out.v_zero = speed(distance, out.source.zero_time, out.receiver.zero_time);
  out.damping_ratio = std::abs(out.source.peak_value) / std::abs(out.receiver.peak_value);

  const std::size_t n = s.size();
  out.source_power = power_spectra(s, n, 1, sample_interval);
  out.receiver_power = power_spectra(r, n, 1, sample_interval);
  const std::vector<double> all = fft_frequencies(n, sample_interval);
  out.frequencies.assign(all.begin(), all.begin() + static_cast<long>(positive_bins(n)));
  out.source_main_frequency = main_frequency(out.source_power, out.frequencies);
  out.receiver_main_frequency = main_frequency(out.receiver_power, out.frequencies);
  return out;
}

}  // namespace granwave
