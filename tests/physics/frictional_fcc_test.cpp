// FCC bar with tangential springs (k_t/k_n = 0.2, mu = 0.5, nothing slides): the
// long-wave speeds of freely rotating particles scale as sqrt(1 + k_t/k_n)
// (validation.md, Bloch theory), and the wave energy, now including the springs, is kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>

#include "wave_run.hpp"

namespace granwave {
namespace {

struct FrictionalCase {
  const char* input;
  int field;
  bool longitudinal;
};

// Names the case in test listings by its input (the default prints its bytes).
void PrintTo(const FrictionalCase& c, std::ostream* os) { *os << c.input; }

class FrictionalFcc : public ::testing::TestWithParam<FrictionalCase> {};

TEST_P(FrictionalFcc, SpeedScalesWithTangentialStiffness) {
  const FrictionalCase c = GetParam();
  const test::ContinuumSpeeds frictionless = test::continuum_speeds(c.input, {"contact.kt=0.0"});
  const double expected = (c.longitudinal ? frictionless.p : frictionless.s) * std::sqrt(1.0 + 0.2);
  const test::WaveRecord run = test::run_wave(c.input, c.field);
  const double speed = run.first_lobe_speed(10, 150);
  std::printf("%s: first-lobe speed %.2f m/s, expected %.2f m/s, energy drift %.2e\n", c.input,
              speed, expected, test::wave_energy_drift(run));
  EXPECT_NEAR(speed, expected, 0.02 * expected);
  EXPECT_LT(test::wave_energy_drift(run), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(KtOverKn02, FrictionalFcc,
                         ::testing::Values(FrictionalCase{"fcc_p_wave_kt02.toml", kVx + 2, true},
                                           FrictionalCase{"fcc_s_wave_kt02.toml", kVx, false}));

}  // namespace
}  // namespace granwave
