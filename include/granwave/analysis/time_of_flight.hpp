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
// The same with a weight per point (weights > 0).
LineFit fit_line_weighted(std::span<const double> x, std::span<const double> y,
                          std::span<const double> weights);

// The reference points of one receiver's signal (thesis 4.2.4): the first lobe (time and
// signed value at its extremum), the first times |signal| reaches 5 % and 10 % of that
// lobe's |value| (linear interpolation between samples), and the first zero crossing after
// the lobe. Times in units of the sample interval times index; NaN where the signal has no
// such point (no arrival, or no zero before the end).
struct Arrival {
  double peak_time, peak_value, time_5, time_10, zero_time;
};
Arrival arrival_of(std::span<const double> signal, double sample_interval, double threshold = 0.1);

// Speeds from the arrival times of a range of receivers at positions z: the slope of the
// least-squares line z(t) for each reference point. NaN if fewer than two receivers have it.
struct FlightSpeeds {
  double peak, at_5, at_10, zero;
};
FlightSpeeds flight_speeds(std::span<const Arrival> arrivals, std::span<const double> z);

// Local speed of the first lobe at each receiver: the slope of z(t) fitted over the five
// receivers centred on it with weights 1, 2, 3, 2, 1 (fewer at the ends of the range).
// NaN where fewer than three neighbours have a lobe.
std::vector<double> local_speeds(std::span<const double> peak_times, std::span<const double> z);

// Wave number of a dispersive pulse travelling at `speed` on the branch
// omega = omega0 sin(k l0 / 2), read as a group velocity: k = (2 / l0) arccos(speed / v0)
// with v0 = omega0 l0 / 2 (thesis 4.1.3, after Fig. 4.5). Returns the wavelength 2 pi / k,
// or NaN when speed >= v0 (no such k) or speed <= 0.
double wavelength_from_speed(double speed, double speed_k0, double layer_spacing);

}  // namespace granwave
