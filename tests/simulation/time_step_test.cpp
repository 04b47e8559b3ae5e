// choose_time_step: the springs and the dampers both bound dt, for a dt given in the input
// and for the automatic one (issue 15, case 5). The reference bar: m = 8.378e-6 kg, kn = 1e5.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "granwave/config/input.hpp"
#include "granwave/simulation/setup.hpp"

namespace granwave {
namespace {

const double kMass = 2000.0 * 4.0 / 3.0 * std::numbers::pi * 1e-9;

Input reference(std::vector<std::string> overrides) {
  return load_input(std::string(GRANWAVE_SOURCE_DIR) + "/inputs/fcc_p_wave.toml", overrides);
}

// The key an InputError names, or "" if the choice is accepted.
std::string refused_key(const Input& input) {
  try {
    choose_time_step(input, kMass);
  } catch (const InputError& e) {
    return e.key();
  }
  return "";
}

TEST(TimeStep, ReferenceRunIsUnchanged) {
  const TimeStepChoice c = choose_time_step(reference({}), kMass);
  EXPECT_EQ(c.dt, 2e-7);
  EXPECT_EQ(c.steps_per_sample, 5);
  EXPECT_TRUE(c.warning.empty());
}

TEST(TimeStep, DampingBeyondTheStabilityOfTheGivenStepIsRefused) {
  // gamma_n = 30 kg/s passed the t_c/10 guard and blew up: 4 gamma_n dt / m_ij = 5.7.
  EXPECT_EQ(refused_key(reference({"contact.gamma_n=30"})), "contact.gamma_n");
  EXPECT_EQ(refused_key(reference({"contact.gamma_t=30", "contact.kt=2e4"})), "contact.gamma_t");
  EXPECT_EQ(refused_key(reference({"background.gamma_b=1e3"})), "background.gamma_b");
  EXPECT_EQ(refused_key(reference({"background.gamma_br=1e3"})), "background.gamma_br");
  // gamma_n = 1 kg/s, the damping study's largest, stays allowed at dt = 2e-7.
  EXPECT_EQ(refused_key(reference({"contact.gamma_n=1"})), "");
}

TEST(TimeStep, AutomaticStepFollowsTheDamping) {
  Input in = reference({"contact.gamma_n=30"});
  in.run.dt.reset();
  const TimeStepChoice c = choose_time_step(in, kMass);
  // 0.5 / (4 gamma_n / m_ij) = 1.745e-8 s, rounded down to divide output.interval = 1e-6.
  const double limit = 0.5 / (4.0 * 30.0 / (0.5 * kMass));
  EXPECT_LE(c.dt, limit);
  EXPECT_GT(c.dt, 0.9 * limit);
  EXPECT_NEAR(c.dt * c.steps_per_sample, 1e-6, 1e-18);
}

TEST(TimeStep, AutomaticStepOfAnAbsurdStiffnessIsRefused) {
  Input in = reference({"contact.kn=1e300"});
  in.run.dt.reset();
  EXPECT_EQ(refused_key(in), "contact.kn");
}

TEST(TimeStep, AllowLargeDtStillWarns) {
  const TimeStepChoice c = choose_time_step(
      reference({"run.allow_large_dt=true", "run.dt=1e-5", "output.interval=1e-5"}), kMass);
  EXPECT_EQ(c.dt, 1e-5);
  EXPECT_NE(c.warning.find("t_c/10"), std::string::npos) << c.warning;
  const TimeStepChoice damped =
      choose_time_step(reference({"run.allow_large_dt=true", "contact.gamma_n=30"}), kMass);
  EXPECT_NE(damped.warning.find("contact.gamma_n"), std::string::npos) << damped.warning;
}

TEST(TimeStep, DurationOfAbsurdlyManyStepsIsRefused) {
  EXPECT_EQ(refused_key(reference({"run.duration=1e13"})), "run.duration");
  EXPECT_EQ(refused_key(reference({"run.duration=1e-8"})), "run.duration");
}

}  // namespace
}  // namespace granwave
