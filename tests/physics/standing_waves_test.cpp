// Standing waves (thesis 5.2, issue 8 acceptance 1 and 3), through `granwave modes`:
// - in the regular bar an inserted mode is an eigenmode: it stays in its mode number and
//   its layer velocities oscillate at the Bloch frequency of its wave number;
// - inserting kappa = 8 and 10 together into the polydisperse bar feeds their difference
//   kappa = 2 more than in the regular bar and more than the two insertions apart.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <numeric>

#include "granwave/lattice/dispersion.hpp"
#include "granwave/reports/lattice_model.hpp"
#include "granwave/workflows/modes.hpp"
#include "wave_run.hpp"

namespace granwave {
namespace {

namespace fs = std::filesystem;

class StandingWaves : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("granwave_standing_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  ModeEnsembleRecord run(const std::string& input, const std::string& name,
                         std::vector<std::string> overrides) const {
    ModesOptions o;
    o.input_file = test::input_path(input);
    overrides.push_back("output.progress=false");
    o.overrides = overrides;
    o.out = (dir_ / name).string();
    SerialCommunicator comm;
    return run_modes(o, comm).record;
  }
  fs::path dir_;
};

// P-branch frequency of the Bloch problem along z at the wave number of mode kappa.
double bloch_frequency(const Input& in, int kappa) {
  const double length = in.packing.layers * lattice_contact_distance(in) / std::sqrt(2.0);
  const double k = 2 * std::numbers::pi * kappa / length;
  const Dispersion d = compute_dispersion(fcc_square_layers(lattice_contact_distance(in)).star,
                                          lattice_parameters(in, true), Vec3{0, 0, 1}, k, 2);
  const int p =
      static_cast<int>(std::find(d.labels.begin(), d.labels.end(), "P") - d.labels.begin());
  return d.omega_at(1, p) / (2 * std::numbers::pi);
}

TEST_F(StandingWaves, RegularBarKeepsEachModeAtItsBlochFrequency) {
  // 0.5 ms: two periods of kappa = 5 (3.8 kHz), sampled every microsecond.
  const ModeEnsembleRecord m =
      run("standing_waves_regular.toml", "regular.h5",
          {"modes.sets=[[5], [20], [50]]", "run.duration=5e-4", "output.interval=1e-6"});
  const Input in = load_input(test::input_path("standing_waves_regular.toml"));
  const double amplitude = in.source.amplitude;
  ASSERT_EQ(m.sets.size(), 3u);
  for (const ModeSetAverage& set : m.sets) {
    const int kappa = set.inserted.front();
    const ModeFieldAverage& v = set.fields.front();  // v_z
    // The layer velocity oscillates at omega(k); its |A| breathes at 2 omega(k).
    const double bloch = bloch_frequency(in, kappa);
    EXPECT_NEAR(v.inserted_frequency_mean.front() / bloch, 1.0, 0.01) << "kappa " << kappa;
    EXPECT_NEAR(m.lattice_frequency[kappa - 1] / bloch, 1.0, 1e-12);
    // Every other band stays below 1e-3 of the inserted amplitude (the largest is the
    // second harmonic 2 kappa of the geometric non-linearity, ~4e-4 at kappa = 10).
    EXPECT_NEAR(v.amplitude_mean[kappa - 1], amplitude, 1e-12 * amplitude);
    double other = 0.0, lowest_share = 1.0;
    for (std::size_t t = 0; t < m.time.size(); ++t) {
      for (int b = 0; b < m.bands; ++b)
        if (b != kappa - 1) other = std::max(other, v.amplitude_mean[t * m.bands + b]);
      // Near the zeros of its breathing the inserted band's share of eq. 5.4 drops (its
      // energy is then elastic); elsewhere it holds nearly all of the spectrum.
      if (v.amplitude_mean[t * m.bands + kappa - 1] > 0.1 * amplitude)
        lowest_share = std::min(lowest_share, v.scaled[t * m.bands + kappa - 1]);
    }
    EXPECT_LT(other, 1e-3 * amplitude) << "kappa " << kappa;
    EXPECT_GT(lowest_share, 0.99) << "kappa " << kappa;
    EXPECT_EQ(set.clapping_mean.back(), 0.0);  // no contact opens in the regular bar
  }
}

// Time mean of A(kappa = 2, t) of one set.
double beat(const ModeSetAverage& set, int bands) {
  const std::vector<double>& a = set.fields.front().amplitude_mean;
  const std::size_t samples = a.size() / bands;
  double sum = 0.0;
  for (std::size_t t = 0; t < samples; ++t) sum += a[t * bands + 1];
  return sum / samples;
}

TEST_F(StandingWaves, BiChromaticBeatIsStrongestInThePolydisperseBar) {
  // 0.8 ms of thesis Fig. 5.17 (right) on one packing, relaxed to the thesis's 1e-7 only
  // (a quarter of the steps of the input's 1e-12; the beat is far above the residual
  // motion this leaves, which sits at kappa = 1).
  const std::vector<std::string> shortened = {"run.duration=8e-4"};
  std::vector<std::string> poly = shortened, regular = shortened;
  poly.push_back("modes.sets=[[8], [10], [8, 10]]");
  poly.push_back("relax.ekin_epot_ratio=1e-7");
  regular.push_back("modes.sets=[[8, 10]]");
  const ModeEnsembleRecord p = run("standing_waves_poly.toml", "poly.h5", poly);
  const ModeEnsembleRecord r = run("standing_waves_regular.toml", "regular.h5", regular);
  const double poly_double = beat(p.sets[2], p.bands);
  const double poly_sum = beat(p.sets[0], p.bands) + beat(p.sets[1], p.bands);
  const double regular_double = beat(r.sets[0], r.bands);
  // Measured: 4.97e-5, 3.05e-5 and 2.3e-7 m/s.
  EXPECT_GT(poly_double, 1.3 * poly_sum);
  EXPECT_GT(poly_double, 30 * regular_double);
}

}  // namespace
}  // namespace granwave
