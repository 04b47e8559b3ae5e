// Arrival times, flight speeds, local speeds and the wavelength estimate on synthetic pulses.
#include "granwave/analysis/time_of_flight.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace granwave {
namespace {

// One positive lobe sin^2 on [t0, t0 + width], then one negative lobe of equal shape.
double pulse(double t, double t0, double width) {
  const double x = (t - t0) / width;
  if (x < 0.0 || x > 2.0) return 0.0;
  const double s = std::sin(std::numbers::pi * x);
  return (x < 1.0 ? 1.0 : -1.0) * s * s;
}

std::vector<double> sampled(double t0, double width, double dt, std::size_t n) {
  std::vector<double> s(n);
  for (std::size_t i = 0; i < n; ++i) s[i] = pulse(static_cast<double>(i) * dt, t0, width);
  return s;
}

TEST(ArrivalOf, ReferencePointsOfAKnownLobe) {
  const double dt = 1e-7, t0 = 3.3e-5, width = 2e-5;
  const Arrival a = arrival_of(sampled(t0, width, dt, 2000), dt);
  EXPECT_NEAR(a.peak_time, t0 + width / 2, 0.02 * dt);
  EXPECT_NEAR(a.peak_value, 1.0, 1e-3);
  // sin^2(pi x) = p at x = asin(sqrt p)/pi.
  const double x5 = std::asin(std::sqrt(0.05)) / std::numbers::pi;
  const double x10 = std::asin(std::sqrt(0.10)) / std::numbers::pi;
  EXPECT_NEAR(a.time_5, t0 + x5 * width, 0.05 * dt);
  EXPECT_NEAR(a.time_10, t0 + x10 * width, 0.05 * dt);
  EXPECT_NEAR(a.zero_time, t0 + width, 1.0 * dt);  // the zero is flat (sin^2): within a sample
}

TEST(ArrivalOf, SilentSignalHasNoArrival) {
  const Arrival a = arrival_of(std::vector<double>(100, 0.0), 1e-6);
  EXPECT_TRUE(std::isnan(a.peak_time));
  EXPECT_TRUE(std::isnan(a.time_5));
}

TEST(FlightSpeeds, PulsesAtConstantSpeedGiveThatSpeed) {
  const double dt = 1e-7, speed = 218.5, width = 2e-5;
  std::vector<Arrival> arrivals;
  std::vector<double> z;
  for (int l = 0; l < 40; ++l) {
    z.push_back(l * 1.4e-3);
    arrivals.push_back(arrival_of(sampled(1e-5 + z.back() / speed, width, dt, 5000), dt));
  }
  const FlightSpeeds v = flight_speeds(arrivals, z);
  EXPECT_NEAR(v.peak, speed, 1e-3 * speed);
  EXPECT_NEAR(v.at_5, speed, 1e-3 * speed);
  EXPECT_NEAR(v.at_10, speed, 1e-3 * speed);
  EXPECT_NEAR(v.zero, speed, 2e-2 * speed);
  std::vector<double> peaks;
  for (const Arrival& a : arrivals) peaks.push_back(a.peak_time);
  for (double local : local_speeds(peaks, z)) EXPECT_NEAR(local, speed, 2e-3 * speed);
}

TEST(LocalSpeeds, FollowAnAcceleratingFront) {
  // z = a t^2 / 2: the local speed at t is a t; the 1-2-3-2-1 weighting is symmetric, so
  // the centred fit of a parabola gives the slope at the centre exactly.
  std::vector<double> t, z;
  for (int i = 0; i < 20; ++i) {
    t.push_back(1e-4 * (i + 1));
    z.push_back(0.5 * 1e6 * t.back() * t.back());
  }
  const std::vector<double> v = local_speeds(t, z);
  for (int i = 2; i < 18; ++i) EXPECT_NEAR(v[i], 1e6 * t[i], 1e-9 * 1e6 * t[i]) << i;
  EXPECT_FALSE(std::isnan(v[0]));  // three neighbours are enough at the ends
}

TEST(WavelengthFromSpeed, InvertsTheSineBranchGroupVelocity) {
  const double l0 = 1.4135e-3, v0 = 218.4;
  // lambda = 10 l0: k l0 / 2 = pi / 10, group velocity v0 cos(pi/10).
  EXPECT_NEAR(wavelength_from_speed(v0 * std::cos(std::numbers::pi / 10), v0, l0), 10 * l0,
              1e-9 * l0);
  EXPECT_TRUE(std::isnan(wavelength_from_speed(v0 * 1.01, v0, l0)));
}

}  // namespace
}  // namespace granwave
