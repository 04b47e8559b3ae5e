// Wave speed against k_t/k_n (thesis Fig. 4.6): DEM first-lobe time of flight, the affine
// stiffness tensor and the long-wave slope of the Bloch branches with free spins. The full
// table of docs/validation.md is the disabled test (scripts/lattice_speed_table.sh runs
// it); the suite runs one shortened case where tensor and Bloch theory disagree.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "granwave/lattice/dispersion.hpp"
#include "granwave/reports/lattice_model.hpp"
#include "wave_run.hpp"

namespace granwave {
namespace {

struct SpeedRow {
  double dem = 0.0, tensor = 0.0, bloch = 0.0;
};

// `last_layer`: the fit runs over layers 10..last_layer, and the run lasts until the
// first lobe has passed it.
SpeedRow speeds(const std::string& input, bool longitudinal, double ratio, int last_layer) {
  const std::string kt = "contact.kt=" + std::to_string(ratio * 1e5);
  const Input in = load_input(test::input_path(input), {kt});
  const BondStar star = fcc_square_layers(lattice_contact_distance(in)).star;
  const LongWaveSpeeds bloch = long_wave_speeds(star, lattice_parameters(in), Vec3{0, 0, 1});
  SpeedRow row;
  row.bloch = longitudinal ? bloch.p : bloch.s[0];
  const test::ContinuumSpeeds tensor = test::continuum_speeds(input, {kt});
  row.tensor = longitudinal ? tensor.p : tensor.s;
  const double distance = (last_layer + 5) * lattice_contact_distance(in) / std::sqrt(2.0);
  const std::string duration = "run.duration=" + std::to_string(1.2 * distance / row.bloch);
  const test::WaveRecord run = test::run_wave(input, longitudinal ? kVx + 2 : kVx, {kt, duration});
  row.dem = run.first_lobe_speed(10, last_layer);
  return row;
}

TEST(LatticeSpeeds, ShearSpeedFollowsBlochNotTheAffineTensor) {
  // k_t/k_n = 1: the tensor, blind to the spins, gives the frictionless S speed times
  // sqrt(1 + 3 k_t/k_n) = 2; with free spins it is sqrt(1 + k_t/k_n) = 1.41.
  const SpeedRow s = speeds("fcc_s_wave.toml", false, 1.0, 80);
  std::printf("S, k_t/k_n = 1: DEM %.2f m/s, tensor %.2f m/s, Bloch %.2f m/s\n", s.dem, s.tensor,
              s.bloch);
  EXPECT_NEAR(s.dem, s.bloch, 0.02 * s.bloch);
  EXPECT_NEAR(s.tensor / s.bloch, std::sqrt(4.0 / 2.0), 1e-6);
}

TEST(LatticeSpeeds, DISABLED_TableAgainstTangentialStiffness) {
  std::printf("speed-table: ktkn P_dem P_tensor P_bloch S_dem S_tensor S_bloch\n");
  for (double ratio : {0.0, 0.2, 0.5, 1.0, 1.5, 2.0}) {
    const SpeedRow p = speeds("fcc_p_wave.toml", true, ratio, 150);
    const SpeedRow s = speeds("fcc_s_wave.toml", false, ratio, 150);
    std::printf("speed-table: %.1f %.2f %.2f %.2f %.2f %.2f %.2f\n", ratio, p.dem, p.tensor,
                p.bloch, s.dem, s.tensor, s.bloch);
    std::fflush(stdout);
    EXPECT_NEAR(p.dem, p.bloch, 0.02 * p.bloch) << ratio;
    EXPECT_NEAR(s.dem, s.bloch, 0.02 * s.bloch) << ratio;
  }
}

}  // namespace
}  // namespace granwave
