#pragma once
// Arrival times of the first lobe of a pulse and wave speeds from them (physics.md 8).
#include <optional>
#include <span>
#include <vector>

namespace granwave {

// Time of the first local extremum of `signal` after it first exceeds
// `threshold` * max|signal|, refined by a parabola through the three samples around it.
// The extremum has the sign of the first crossing. Empty if the signal never rises.
std::optional<double> first_lobe_time(std::span<const double> signal, double sample_interval,
                                      double threshold = 0.1);

struct LineFit {
  double slope = 0.0;
  double intercept = 0.0;
  double rms_residual = 0.0;
};

// Least-squares y = slope * x + intercept.
LineFit fit_line(std::span<const double> x, std::span<const double> y);

}  // namespace granwave
