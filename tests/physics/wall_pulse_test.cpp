// A wall pulse through the regular FCC bar (inputs/fcc_wall_pulse.toml, issue 17
// acceptance 1): the speeds from the source and receiver walls' stresses are the bar's
// V_pz (validation.md), and the fixed receiver wall doubles the incident stress.
#include "granwave/analysis/wall_pulse.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "wave_run.hpp"

namespace granwave {
namespace {

constexpr double kSpeedPz = 218.51;  // m/s, validation.md (delta/a = 1e-3)

TEST(WallPulse, ArrivesAtTheBarsLongWaveSpeed) {
  const Input in = load_input(test::input_path("fcc_wall_pulse.toml"));
  SerialCommunicator comm;
  Simulation sim(in, comm);
  sim.prepare();
  const std::vector<std::string> names = sim.global_fields();
  const auto index_of = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const std::size_t source = index_of("wall_z_lower_stress"),
                    receiver = index_of("wall_z_upper_stress");
  const std::size_t source_z = index_of("wall_z_lower_position");
  const std::size_t receiver_z = index_of("wall_z_upper_position");
  ASSERT_LT(receiver_z, names.size());
  std::vector<double> s, r;
  const auto keep = [&] {
    const Sample& now = sim.sample();
    s.push_back(now.global(static_cast<int>(source)));
    r.push_back(now.global(static_cast<int>(receiver)));
  };
  keep();
  const double distance = sim.sample().global(static_cast<int>(receiver_z)) -
                          sim.sample().global(static_cast<int>(source_z));
  sim.advance_sampled(keep);
  const WallPulse w = analyze_wall_pulse(s, r, in.output.interval, distance);
  std::printf("wall pulse over %.4f m: v_5 %.2f, v_10 %.2f, v_m %.2f, v_0 %.2f m/s, ratio %.4f\n",
              distance, w.v_5, w.v_10, w.v_peak, w.v_zero, w.damping_ratio);
  for (const double v : {w.v_5, w.v_10, w.v_peak, w.v_zero})
    EXPECT_NEAR(v, kSpeedPz, 0.02 * kSpeedPz);
  // Stress at a fixed wall: the incident pulse and its reflection, twice the source's.
  EXPECT_NEAR(w.damping_ratio, 0.5, 0.05);
}

}  // namespace
}  // namespace granwave
