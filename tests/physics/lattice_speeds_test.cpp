// Wave speed against k_t/k_n (thesis Fig. 4.6): DEM first-lobe time of flight, the affine
// stiffness tensor and the long-wave slope of the Bloch branches with free spins. The full
// table of docs/validation.md is the disabled test (scripts/lattice_speed_table.sh runs
// it); the suite runs one shortened case where tensor and Bloch theory disagree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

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

// Zero-phase low pass: a Blackman-windowed sinc with its transition from f_pass to f_stop
// [Hz]; the signal is taken as zero outside the record.
std::vector<double> low_pass(const std::vector<double>& s, double dt, double f_pass,
                             double f_stop) {
  const double cut = 0.5 * (f_pass + f_stop) * dt;  // cycles per sample
  const int half = int(std::ceil(2.75 / ((f_stop - f_pass) * dt)));
  std::vector<double> taps(2 * half + 1);
  double sum = 0.0;
  for (int n = -half; n <= half; ++n) {
    const double x = 2.0 * M_PI * cut * n;
    const double sinc = n == 0 ? 1.0 : std::sin(x) / x;
    const double phase = M_PI * (n + half) / half;
    taps[n + half] = sinc * (0.42 - 0.5 * std::cos(phase) + 0.08 * std::cos(2.0 * phase));
    sum += taps[n + half];
  }
  std::vector<double> out(s.size(), 0.0);
  for (std::size_t i = 0; i < s.size(); ++i)
    for (int n = -half; n <= half; ++n) {
      const long j = long(i) - n;
      if (j >= 0 && j < long(s.size())) out[i] += taps[n + half] / sum * s[j];
    }
  return out;
}

TEST(LatticeSpeeds, ShearLobeAtKtTwoOutrunsTheSlopeOnlyThroughSpinBandRipples) {
  // k_t/k_n = 2: the 10 % first-lobe rule of v_x locks onto ripples of the R_s band that
  // ride the front (the S branch ends at 77.7 kHz, R_s starts at 92.0 kHz). Low-passed
  // into that gap, the signal holds the S branch alone and its first lobe follows the
  // slope as at smaller k_t (validation.md, "The S first lobe at k_t/k_n = 2").
  const std::string kt = "contact.kt=2e5";
  const Input in = load_input(test::input_path("fcc_s_wave.toml"), {kt});
  const BravaisLattice lattice = fcc_square_layers(lattice_contact_distance(in));
  const Vec3 z{0, 0, 1};
  const BlochParameters p = lattice_parameters(in);
  const double slope = long_wave_speeds(lattice.star, p, z).s[0];
  const Dispersion d = compute_dispersion(lattice.star, p, z, zone_edge(lattice, z), 2001);
  double s_top = 0.0, spin_bottom = INFINITY;
  for (std::size_t i = 0; i < d.k.size(); ++i)
    for (int b = 0; b < kBranches; ++b) {
      const double f = d.omega_at(i, b) / (2.0 * M_PI);
      if (d.labels[b] == "S") s_top = std::max(s_top, f);
      if (d.labels[b] == "R_s") spin_bottom = std::min(spin_bottom, f);
    }
  ASSERT_LT(s_top, spin_bottom);
  const double distance = 85 * lattice_contact_distance(in) / std::sqrt(2.0);
  const std::string duration = "run.duration=" + std::to_string(distance / slope + 2.5e-4);
  test::WaveRecord run = test::run_wave("fcc_s_wave.toml", kVx, {kt, duration});
  const double raw = run.first_lobe_speed(10, 80);
  for (std::vector<double>& layer : run.field)
    layer = low_pass(layer, run.interval, s_top, spin_bottom);
  const double s_band = run.first_lobe_speed(10, 80);
  std::printf(
      "S, k_t/k_n = 2: slope %.2f m/s, first lobe %.2f m/s, S band only %.2f m/s "
      "(low pass %.1f to %.1f kHz)\n",
      slope, raw, s_band, s_top / 1e3, spin_bottom / 1e3);
  EXPECT_GT(raw, 1.01 * slope);
  EXPECT_NEAR(s_band, slope, 0.006 * slope);
  EXPECT_LT(s_band, slope);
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
