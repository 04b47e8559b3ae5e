// Ensembles: averages of |F| with their standard errors, and a killed ensemble that
// resumes to the same file as an uninterrupted one.
#include "granwave/workflows/ensemble.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "granwave/config/input.hpp"
#include "granwave/io/hdf5_io.hpp"

namespace granwave {
namespace {

namespace fs = std::filesystem;

class Ensemble : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("granwave_ensemble_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  EnsembleOptions options(const std::string& out, int realizations) const {
    EnsembleOptions o;
    o.input_file = std::string(GRANWAVE_SOURCE_DIR) + "/inputs/poly_p_wave_da2.toml";
    o.overrides = {"packing.layers=20", "run.duration=2e-4", "output.progress=false"};
    o.realizations = realizations;
    o.out = (dir_ / out).string();
    return o;
  }
  fs::path dir_;
};

const char* kDatasets[] = {"time",
                           "layer_z",
                           "frequency",
                           "wavenumber",
                           "signal_mean",
                           "signal_stderr",
                           "clapping_mean",
                           "spectrum_mean",
                           "spectrum_stderr",
                           "dispersion_mean",
                           "dispersion_stderr",
                           "realizations/seed",
                           "realizations/coordination_number",
                           "realizations/relax_steps",
                           "realizations/speed",
                           "realizations/clapping"};

std::vector<double> dataset(const std::string& file, const std::string& name) {
  const h5::ScopedErrorSilence silence;
  const h5::File f = h5::open_file(file, H5F_ACC_RDONLY);
  const h5::Group g = h5::open_group(f.get(), "ensemble");
  const auto slash = name.find('/');
  if (slash == std::string::npos) return h5::read_dataset<double>(g.get(), name);
  const h5::Group sub = h5::open_group(g.get(), name.substr(0, slash));
  return h5::read_dataset<double>(sub.get(), name.substr(slash + 1));
}

void expect_same_ensemble(const std::string& a, const std::string& b) {
  for (const char* name : kDatasets) {
    const auto x = dataset(a, name), y = dataset(b, name);
    ASSERT_EQ(x.size(), y.size()) << name;
    EXPECT_EQ(0, std::memcmp(x.data(), y.data(), x.size() * sizeof(double))) << name;
  }
}

TEST_F(Ensemble, KilledMidwayAndResumedEqualsUninterrupted) {
  SerialCommunicator comm;
  const EnsembleOptions whole = options("whole.h5", 3);
  const EnsembleOutcome first = run_ensemble(whole, comm);
  EXPECT_EQ(first.ran, 3);

  EnsembleOptions killed = options("killed.h5", 3);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    killed.after_realization = [](int index) {
      if (index == 1) _exit(0);  // dies after two realization files
    };
    run_ensemble(killed, comm);
    _exit(1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_FALSE(fs::exists(killed.out));
  EXPECT_TRUE(fs::exists(realization_path(killed.out, 1)));
  EXPECT_FALSE(fs::exists(realization_path(killed.out, 2)));
  // A kill during a write leaves a partial file under another name; it is redone.
  std::ofstream(realization_path(killed.out, 2) + ".partial") << "torn";

  const EnsembleOutcome resumed = run_ensemble(killed, comm);
  EXPECT_EQ(resumed.skipped, 2);
  EXPECT_EQ(resumed.ran, 1);
  expect_same_ensemble(whole.out, killed.out);

  // The realizations are seeded differently, so they differ; the summaries say how.
  const auto seeds = dataset(whole.out, "realizations/seed");
  EXPECT_EQ(seeds, (std::vector<double>{1, 2, 3}));
  const auto c = dataset(whole.out, "realizations/coordination_number");
  for (double x : c) {
    EXPECT_GT(x, 9.0);
    EXPECT_LT(x, 11.0);
  }
  EXPECT_NE(c[0], c[1]);
  const auto speed = dataset(whole.out, "realizations/speed");
  for (double v : speed) EXPECT_NEAR(v, 200.0, 20.0);  // below the FCC 250 m/s
  const auto stderr_signal = dataset(whole.out, "signal_stderr");
  double largest = 0.0;
  for (double s : stderr_signal) largest = std::max(largest, s);
  EXPECT_GT(largest, 0.0);
}

TEST_F(Ensemble, RefusesRealizationFilesOfAnotherInput) {
  SerialCommunicator comm;
  run_ensemble(options("e.h5", 1), comm);
  EnsembleOptions other = options("e.h5", 1);
  other.overrides.push_back("contact.kn=2e5");
  EXPECT_THROW(run_ensemble(other, comm), FileError);  // the part file is the bad input
}

TEST_F(Ensemble, NeedsPolydispersity) {
  SerialCommunicator comm;
  EnsembleOptions o = options("e.h5", 2);
  o.overrides.push_back("packing.polydispersity.enabled=false");
  EXPECT_THROW(run_ensemble(o, comm), InputError);
}

TEST(EnsembleAverage, MeanAndStandardErrorOfTheMagnitudes) {
  std::vector<RealizationRecord> all(3);
  const double values[3] = {1.0, 2.0, 6.0};  // mean 3, sample variance 7
  for (int r = 0; r < 3; ++r) {
    RealizationRecord& x = all[r];
    x.field = "v_z";
    x.samples = 2;
    x.layers = 1;
    x.interval = 1e-6;
    x.layer_spacing = 1e-3;
    x.time = {0.0, 1e-6};
    x.layer_z = {0.5e-3};
    x.signal = {values[r], -values[r]};
    x.clapping = {0.0, values[r]};
    x.spectrum = {values[r], 2 * values[r]};
    x.dispersion = {values[r], 0.0};
    x.summary.index = r;
  }
  const EnsembleRecord e = average_realizations(all);
  EXPECT_DOUBLE_EQ(e.signal_mean[0], 3.0);
  EXPECT_DOUBLE_EQ(e.signal_mean[1], -3.0);
  EXPECT_DOUBLE_EQ(e.spectrum_mean[1], 6.0);
  EXPECT_DOUBLE_EQ(e.signal_stderr[0], std::sqrt(7.0 / 3.0));
  EXPECT_DOUBLE_EQ(e.spectrum_stderr[1], 2.0 * std::sqrt(7.0 / 3.0));
  EXPECT_DOUBLE_EQ(e.dispersion_stderr[1], 0.0);
  ASSERT_EQ(e.realizations.size(), 3u);
  EXPECT_EQ(e.realizations[2].index, 2);
}

}  // namespace
}  // namespace granwave
