// Monodisperse frictionless FCC bar against validation.md: stiffness tensor, P and S
// time-of-flight speeds, and conservation of the wave energy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "wave_run.hpp"

namespace granwave {
namespace {

TEST(FrictionlessFcc, StiffnessTensorRatiosAndSpeeds) {
  const test::ContinuumSpeeds v = test::continuum_speeds("fcc_p_wave.toml");
  EXPECT_NEAR(v.c(0, 0, 0, 0) / v.c(2, 2, 2, 2), 1.25, 1e-6);
  EXPECT_NEAR(v.c(2, 0, 2, 0) / v.c(1, 0, 1, 0), 2.0, 1e-6);
  EXPECT_NEAR(v.c(2, 2, 2, 2) / v.c(2, 0, 2, 0), 2.0, 1e-6);
  EXPECT_NEAR(v.p, 218.51, 218.51 * 1e-3);
  EXPECT_NEAR(v.s, 154.51, 154.51 * 1e-3);
}

TEST(FrictionlessFcc, PWaveTimeOfFlightAndEnergy) {
  const test::ContinuumSpeeds v = test::continuum_speeds("fcc_p_wave.toml");
  const test::WaveRecord run = test::run_wave("fcc_p_wave.toml", kVx + 2);
  const double speed = run.first_lobe_speed(10, 150);
  RecordProperty("p_speed", std::to_string(speed));
  std::printf("P wave: first-lobe speed %.2f m/s, V_pz %.2f m/s, energy drift %.2e\n", speed, v.p,
              test::wave_energy_drift(run));
  EXPECT_NEAR(speed, v.p, 0.02 * v.p);
  EXPECT_LT(test::wave_energy_drift(run), 1e-3);
}

TEST(FrictionlessFcc, SWaveTimeOfFlightAndEnergy) {
  const test::ContinuumSpeeds v = test::continuum_speeds("fcc_s_wave.toml");
  const test::WaveRecord run = test::run_wave("fcc_s_wave.toml", kVx);
  const double speed = run.first_lobe_speed(10, 150);
  std::printf("S wave: first-lobe speed %.2f m/s, V_sz %.2f m/s, energy drift %.2e\n", speed, v.s,
              test::wave_energy_drift(run));
  EXPECT_NEAR(speed, v.s, 0.02 * v.s);
  EXPECT_LT(test::wave_energy_drift(run), 1e-3);
}

}  // namespace
}  // namespace granwave
