// The noise floor on synthetic records with known answers: a Gaussian pulse travelling at a
// known speed, with and without motion of its own before the pulse arrives.
#include "granwave/analysis/noise_floor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace granwave {
namespace {

constexpr std::size_t kLayers = 6, kSamples = 400;
constexpr double kInterval = 1e-6, kSpacing = 1e-3, kSpeed = 200.0;

struct Record {
  std::vector<double> data = std::vector<double>(kLayers * kSamples, 0.0);
  std::vector<int> receivers{1, 2, 3, 4, 5};
  std::vector<double> distance{kSpacing, 2 * kSpacing, 3 * kSpacing, 4 * kSpacing, 5 * kSpacing};
  double& at(std::size_t n, std::size_t l) { return data[n * kLayers + l]; }
};

// A Gaussian pulse of peak `peak` and width 5 us centred on layer l at
// l * spacing / speed + 40 us.
Record pulse(double peak) {
  Record r;
  for (std::size_t l = 1; l < kLayers; ++l)
    for (std::size_t n = 0; n < kSamples; ++n) {
      const double t = n * kInterval - (l * kSpacing / kSpeed + 40 * kInterval);
      r.at(n, l) = peak * std::exp(-t * t / (2 * 5e-6 * 5e-6));
    }
  return r;
}

NoiseFloor floor_of(const Record& r, double bound = 2 * kSpeed) {
  return noise_floor(r.data, kLayers, kSamples, kInterval, r.receivers, r.distance, bound);
}

TEST(NoiseFloor, QuietSamplesEndAtTheEarliestArrival) {
  const NoiseFloor f = floor_of(pulse(1.0));
  ASSERT_EQ(f.receivers.size(), 5u);
  // Layer 1 at 1 mm: nothing before 1e-3 / 400 = 2.5 us, samples 0, 1, 2.
  EXPECT_EQ(f.receivers[0].quiet_samples, 3u);
  EXPECT_EQ(f.receivers[4].quiet_samples, 13u);  // 12.5 us
}

TEST(NoiseFloor, CleanPulseHasNoFloor) {
  const NoiseFloor f = floor_of(pulse(2.0));
  for (const ReceiverNoise& r : f.receivers) {
    EXPECT_NEAR(r.peak, 2.0, 1e-3);
    // The quiet samples end at least 8.5 widths before the centre: exp(-36) of the peak.
    EXPECT_LT(r.ratio, 1e-6);
  }
  EXPECT_LT(f.worst_ratio(), kNoiseFloorFraction);
}

TEST(NoiseFloor, MotionBeforeTheArrivalIsMeasuredAgainstThePeak) {
  Record r = pulse(1.0);
  // Layer 4 creeps at 3 % of the peak from sample 5 on, before anything can arrive (10 us).
  for (std::size_t n = 5; n < kSamples; ++n) r.at(n, 4) += 0.03;
  const NoiseFloor f = floor_of(r);
  ASSERT_GE(f.worst, 0);
  const ReceiverNoise& worst = f.receivers[static_cast<std::size_t>(f.worst)];
  EXPECT_EQ(worst.layer, 4);
  EXPECT_NEAR(worst.noise, 0.03, 1e-12);
  EXPECT_NEAR(worst.ratio, 0.03 / worst.peak, 1e-12);
  EXPECT_GT(f.worst_ratio(), kNoiseFloorFraction);
}

TEST(NoiseFloor, RelativeToTheStateAtExcitation) {
  // A static stress (sample 0's value everywhere) is not motion.
  Record r = pulse(1.0);
  for (std::size_t n = 0; n < kSamples; ++n) r.at(n, 3) += -50.0;
  EXPECT_LT(floor_of(r).worst_ratio(), 1e-6);
}

TEST(NoiseFloor, ReceiversTooCloseForAQuietSampleAreSkipped) {
  // At 100 km/s even the farthest receiver is reached within the first sample interval.
  const NoiseFloor f = floor_of(pulse(1.0), 1e5);
  EXPECT_TRUE(f.receivers.empty());
  EXPECT_EQ(f.worst, -1);
  EXPECT_EQ(f.worst_ratio(), 0.0);
}

TEST(NoiseFloor, RefusesMismatchedInput) {
  Record r = pulse(1.0);
  r.distance.pop_back();
  EXPECT_THROW(floor_of(r), std::invalid_argument);
  Record s = pulse(1.0);
  s.receivers[0] = static_cast<int>(kLayers);
  EXPECT_THROW(floor_of(s), std::invalid_argument);
}

}  // namespace
}  // namespace granwave
