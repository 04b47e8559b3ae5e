// The wall sound test's products on synthetic signals with known answers: a pulse that
// reaches the receiver later by a known delay and smaller by a known factor.
#include "granwave/analysis/wall_pulse.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace granwave {
namespace {

// One period of a raised cosine pulse of period T starting at t0, on an offset (the
// wall's static stress), sampled every dt.
std::vector<double> pulse(std::size_t n, double dt, double t0, double period, double height,
                          double offset) {
  std::vector<double> out(n, offset);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = static_cast<double>(i) * dt - t0;
    if (u > 0.0 && u < period)
      out[i] += 0.5 * height * (1.0 - std::cos(2.0 * std::numbers::pi * u / period));
  }
  return out;
}

TEST(WallPulse, SpeedsAndDampingOfADelayedWeakerCopy) {
  const double dt = 1e-7, period = 3e-5, delay = 4e-5, distance = 1e-3;
  const std::size_t n = 4000;
  const auto source = pulse(n, dt, 0.0, period, 3.0, 10.0);
  const auto receiver = pulse(n, dt, delay, period, 1.0, 2.0);
  const WallPulse w = analyze_wall_pulse(source, receiver, dt, distance);
  // Every reference point moves by the delay: distance / delay = 25 m/s.
  EXPECT_NEAR(w.v_peak, distance / delay, 1e-6 * distance / delay);
  EXPECT_NEAR(w.v_5, distance / delay, 1e-3 * distance / delay);
  EXPECT_NEAR(w.v_10, distance / delay, 1e-3 * distance / delay);
  EXPECT_NEAR(w.damping_ratio, 3.0, 1e-6);
  EXPECT_NEAR(w.source.peak_time, 0.5 * period, dt);
  // A raised cosine comes back to zero one period after it starts, at both walls.
  EXPECT_NEAR(w.v_zero, distance / delay, 1e-2 * distance / delay);
}

TEST(WallPulse, ZeroCrossingAndTheMainFrequencyOfAWavelet) {
  // A two-lobe wavelet sin(2 pi f u) over one period: its zero after the first lobe is at
  // half the period; its spectrum peaks near f.
  const double dt = 1e-7, f = 3.3e4, delay = 2e-5, distance = 5e-4;
  const std::size_t n = 20000;
  std::vector<double> source(n, 0.0), receiver(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    if (t < 1.0 / f) source[i] = std::sin(2.0 * std::numbers::pi * f * t);
    if (t > delay && t < delay + 1.0 / f)
      receiver[i] = 0.5 * std::sin(2.0 * std::numbers::pi * f * (t - delay));
  }
  const WallPulse w = analyze_wall_pulse(source, receiver, dt, distance);
  EXPECT_NEAR(w.source.zero_time, 0.5 / f, dt);
  EXPECT_NEAR(w.v_zero, distance / delay, 1e-3 * distance / delay);
  EXPECT_NEAR(w.damping_ratio, 2.0, 1e-6);
  // One period of a sine: the power peaks a little below f (within 20 %).
  EXPECT_NEAR(w.source_main_frequency, f, 0.2 * f);
  EXPECT_DOUBLE_EQ(w.source_main_frequency, w.receiver_main_frequency);
}

TEST(WallPulse, RefusesSignalsOfDifferentLengths) {
  const std::vector<double> a(10, 0.0), b(9, 0.0);
  EXPECT_THROW(analyze_wall_pulse(a, b, 1e-6, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace granwave
