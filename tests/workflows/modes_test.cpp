// `granwave modes` as a job: one packing file and one realization file per seed, a killed
// job that resumes to the same mode file, and the inputs it refuses.
#include "granwave/workflows/modes.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "granwave/io/hdf5_io.hpp"

namespace granwave {
namespace {

namespace fs = std::filesystem;

class Modes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("granwave_modes_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A 4x4x20 polydisperse bar, 400 steps: mode sets {2}, {5}, {3, 4}.
  ModesOptions options(const std::string& out, int realizations,
                       const std::string& input = "standing_waves_poly.toml") const {
    ModesOptions o;
    o.input_file = std::string(GRANWAVE_SOURCE_DIR) + "/inputs/" + input;
    o.overrides = {"packing.layers=20", "run.duration=8e-5", "output.interval=1e-6",
                   "modes.sets=[[2], [5], [3, 4]]", "output.progress=false"};
    o.realizations = realizations;
    o.out = (dir_ / out).string();
    return o;
  }
  fs::path dir_;
};

std::vector<double> dataset(const std::string& file, const std::string& group,
                            const std::string& name) {
  const h5::ScopedErrorSilence silence;
  const h5::File f = h5::open_file(file, H5F_ACC_RDONLY);
  h5::Group g = h5::open_group(f.get(), "modes");
  std::size_t start = 0;
  for (std::size_t slash = group.find('/'); !group.empty(); slash = group.find('/', start)) {
    g = h5::open_group(g.get(), group.substr(start, slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return h5::read_dataset<double>(g.get(), name);
}

const std::pair<const char*, const char*> kDatasets[] = {{"", "early_time"},
                                                         {"", "time"},
                                                         {"set_00/v_z", "early_amplitude_mean"},
                                                         {"set_00/v_z", "early_amplitude_stderr"},
                                                         {"set_01/v_z", "amplitude_mean"},
                                                         {"set_02/v_z", "image_mean"},
                                                         {"set_02/v_z", "inserted_frequency_mean"},
                                                         {"set_01/rates", "into"},
                                                         {"set_01/rates/per_realization", "c_i"},
                                                         {"superposition/v_z", "image"},
                                                         {"linear_growth", "c_i"},
                                                         {"linear_growth", "c_hat_per_realization"},
                                                         {"realizations", "coordination_number"}};

TEST_F(Modes, KilledMidwayAndResumedEqualsUninterrupted) {
  SerialCommunicator comm;
  const ModesOptions whole = options("whole.h5", 2);
  const ModesOutcome first = run_modes(whole, comm);
  EXPECT_EQ(first.realizations.ran, 2);
  // One relaxed packing per seed, kept next to the realization files.
  EXPECT_TRUE(fs::exists(whole.out + ".parts/packing_00000.h5"));
  EXPECT_TRUE(fs::exists(whole.out + ".parts/packing_00001.h5"));
  const ModeEnsembleRecord& m = first.record;
  ASSERT_EQ(m.sets.size(), 3u);
  EXPECT_TRUE(m.sets[0].has_rates);
  EXPECT_FALSE(m.sets[2].has_rates);  // bi-chromatic
  ASSERT_TRUE(m.has_linear_growth);
  EXPECT_EQ(m.linear_growth.inserted, (std::vector<int>{2, 5}));
  EXPECT_EQ(m.linear_growth.c_hat_per_realization.size(), 2u);
  EXPECT_NE(m.linear_growth.c_hat_per_realization[0], m.linear_growth.c_hat_per_realization[1]);
  EXPECT_GT(m.linear_growth.c_hat, 0.0);
  EXPECT_EQ(m.early_time.size(), 101u);
  // b^i = sum_j b^i_j: eq. 5.4 makes the scaled bands sum to one at every sample.
  EXPECT_NEAR(m.sets[1].rates.sum_into / m.sets[1].rates.decay, 1.0, 1e-9);

  ModesOptions killed = options("killed.h5", 2);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    killed.after_realization = [](int) { _exit(0); };  // dies after the first packing
    run_modes(killed, comm);
    _exit(1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_FALSE(fs::exists(killed.out));
  EXPECT_TRUE(fs::exists(realization_path(killed.out, 0)));
  EXPECT_FALSE(fs::exists(realization_path(killed.out, 1)));
  const ModesOutcome resumed = run_modes(killed, comm);
  EXPECT_EQ(resumed.realizations.skipped, 1);
  EXPECT_EQ(resumed.realizations.ran, 1);
  for (const auto& [group, name] : kDatasets) {
    const auto x = dataset(whole.out, group, name), y = dataset(killed.out, group, name);
    ASSERT_EQ(x.size(), y.size()) << group << "/" << name;
    EXPECT_EQ(0, std::memcmp(x.data(), y.data(), x.size() * sizeof(double)))
        << group << "/" << name;
  }

  // Another fit window reuses the realizations: only the fits change.
  ModesOptions refit = options("whole.h5", 2);
  refit.overrides.push_back("modes.fit_first=5");
  const ModesOutcome again = run_modes(refit, comm);
  EXPECT_EQ(again.realizations.skipped, 2);
  EXPECT_EQ(again.record.sets[1].fields[0].early_amplitude_mean,
            first.record.sets[1].fields[0].early_amplitude_mean);
  EXPECT_NE(again.record.sets[1].rates.decay, first.record.sets[1].rates.decay);
  EXPECT_EQ(again.record.fit_first, 5);

  // Realization files from another input are not mixed in.
  ModesOptions changed = options("whole.h5", 2);
  changed.overrides.push_back("source.amplitude=0.02");
  EXPECT_THROW(run_modes(changed, comm), FileError);  // the part file is the bad input
}

TEST_F(Modes, RegularBarIsOnePackingWithoutRelaxation) {
  SerialCommunicator comm;
  const ModesOptions o = options("regular.h5", 1, "standing_waves_regular.toml");
  const ModeEnsembleRecord m = run_modes(o, comm).record;
  EXPECT_FALSE(fs::exists(o.out + ".parts/packing_00000.h5"));
  ASSERT_EQ(m.realizations.size(), 1u);
  EXPECT_EQ(m.realizations[0].relax.method, "none");
  EXPECT_EQ(m.realizations[0].relax.coordination_number, 12.0);
  // Its mode numbers mix only through the geometric non-linearity (harmonics, in
  // proportion to the amplitude): c_hat is a thousandth of a packing's (measured 1.1e-3).
  const ModeEnsembleRecord poly = run_modes(options("poly.h5", 1), comm).record;
  EXPECT_GT(poly.linear_growth.c_hat, 1e6);
  EXPECT_LT(std::abs(m.linear_growth.c_hat), 1e-2 * poly.linear_growth.c_hat);
  ModesOptions two = options("two.h5", 2, "standing_waves_regular.toml");
  EXPECT_THROW(run_modes(two, comm), InputError);  // seeds would change nothing
}

TEST_F(Modes, LatticeHeightsMakeTheInsertedProfileAnExactMode) {
  SerialCommunicator comm;
  ModesOptions mean = options("mean.h5", 1), lattice = options("lattice.h5", 1);
  lattice.overrides.push_back("source.standing_wave_z=\"lattice\"");
  const ModeEnsembleRecord a = run_modes(mean, comm).record, b = run_modes(lattice, comm).record;
  // Set {5}: at t = 0 the relaxed layers' mean heights leak into the other bands, the
  // lattice heights do not.
  const std::vector<double>& leaky = a.sets[1].fields[0].early_amplitude_mean;
  const std::vector<double>& exact = b.sets[1].fields[0].early_amplitude_mean;
  double leak = 0.0, none = 0.0;
  for (int band = 0; band < a.bands; ++band) {
    if (band == 4) continue;
    leak = std::max(leak, leaky[band]);
    none = std::max(none, exact[band]);
  }
  EXPECT_GT(leak, 1e-6 * 0.01);
  EXPECT_LT(none, 1e-14 * 0.01);
  EXPECT_NEAR(exact[4], 0.01, 1e-15);
}

TEST_F(Modes, DisplacementAndEnergySpectraToo) {
  SerialCommunicator comm;
  ModesOptions o = options("fields.h5", 1, "standing_waves_regular.toml");
  o.overrides.push_back("modes.fields=[\"v_z\", \"u_z\", \"epot\"]");
  o.overrides.push_back("run.duration=4e-4");  // two periods of kappa = 2 on 20 layers
  const ModeEnsembleRecord m = run_modes(o, comm).record;
  ASSERT_EQ(m.fields, (std::vector<std::string>{"v_z", "u_z", "epot"}));
  const ModeSetAverage& set = m.sets[0];  // kappa = 2
  ASSERT_EQ(set.fields.size(), 3u);
  const double f_v = set.fields[0].inserted_frequency_mean[0];
  const double f_u = set.fields[1].inserted_frequency_mean[0];
  EXPECT_NEAR(f_u / f_v, 1.0, 0.01);  // the displacement oscillates with the velocity
  EXPECT_NEAR(f_v / m.lattice_frequency[1], 1.0, 0.01);
  // The displacement starts at zero and peaks a quarter period later.
  EXPECT_EQ(set.fields[1].amplitude_mean[1], 0.0);
  // The contacts carry a preload f0, so a layer's elastic energy changes to first order in
  // the strain (by f0 times the change of overlap): it oscillates in mode kappa as well.
  EXPECT_NEAR(set.fields[2].inserted_frequency_mean[0] / f_v, 1.0, 0.01);
  // The rates come from the first field.
  EXPECT_EQ(set.rates.decay, run_modes(options("vz.h5", 1, "standing_waves_regular.toml"), comm)
                                 .record.sets[0]
                                 .rates.decay);
}

TEST_F(Modes, RefusesWhatTheProtocolCannotRun) {
  SerialCommunicator comm;
  auto error_key = [&](std::vector<std::string> extra) {
    ModesOptions o = options("bad.h5", 1);
    o.overrides.insert(o.overrides.end(), extra.begin(), extra.end());
    try {
      run_modes(o, comm);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("<none>");
  };
  EXPECT_EQ(error_key({"source.type=\"velocity_pulse\""}), "source.type");
  EXPECT_EQ(error_key({"modes.fields=[\"v_q\"]"}), "modes.fields");
  EXPECT_EQ(error_key({"run.duration=1e-5"}), "modes.early_steps");  // 50 steps < 100
  EXPECT_FALSE(fs::exists(dir_ / "bad.h5"));
}

}  // namespace
}  // namespace granwave
