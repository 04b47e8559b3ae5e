#pragma once
// The sound test of thesis 4.2.4: a pulse sent from one wall and received at the opposite
// one, both seen as the change of their normal stress sigma(t) - sigma(0). Speeds from the
// delay between the two signals' reference points (analysis/time_of_flight.hpp's
// arrival_of: 5 % and 10 % of the peak, the peak, the zero after it) over the distance
// between the walls; the damping ratio is the source's peak over the receiver's; the power
// spectra's main frequencies show the filtering.
#include <span>
#include <vector>

#include "granwave/analysis/time_of_flight.hpp"

namespace granwave {

struct WallPulse {
  Arrival source, receiver;  // reference points of sigma - sigma(0), times in s
  double distance = 0.0;     // between the walls at t = 0 [m]
  double v_5 = 0.0, v_10 = 0.0, v_peak = 0.0, v_zero = 0.0;  // NaN where a point is missing
  double damping_ratio = 0.0;                                // |source peak| / |receiver peak|
  std::vector<double> frequencies;                           // [Hz], bins 0 .. T/2
  std::vector<double> source_power, receiver_power;          // |transform|^2 per bin
  double source_main_frequency = 0.0, receiver_main_frequency = 0.0;  // largest bin > 0
};

// `source` and `receiver` are the walls' stresses sampled every `sample_interval` from
// t = 0 (the first sample is sigma(0)).
WallPulse analyze_wall_pulse(std::span<const double> source, std::span<const double> receiver,
                             double sample_interval, double distance);

}  // namespace granwave
