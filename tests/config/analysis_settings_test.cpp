// load_analysis_settings: the [analysis] table of a stored input plus analysis.* overrides.
#include <gtest/gtest.h>

#include "granwave/config/input.hpp"

namespace granwave {
namespace {

TEST(AnalysisSettings, DefaultsWithoutATable) {
  const AnalysisInput a = load_analysis_settings("[run]\nduration = 1e-3\n", "run.h5", {});
  EXPECT_EQ(a.field, "auto");
  // Derived from the run's layer count by analyze (analysis_layers_test in tests/reports).
  EXPECT_FALSE(a.fit_layers.has_value());
  EXPECT_FALSE(a.srt_layers.has_value());
  EXPECT_EQ(a.dispersion_layers, (std::vector<int>{0, -1}));
  EXPECT_EQ(a.phi, 4.0);
  EXPECT_EQ(a.cutoff_factor, 6.0);
  EXPECT_EQ(a.window, 0.0);
}

TEST(AnalysisSettings, StoredTableThenOverrides) {
  const std::string stored =
      "[analysis]\nfield = 'sigma_zz'\nphi = 2.0\n[packing]\ntype = 'file'\n";
  const AnalysisInput a =
      load_analysis_settings(stored, "run.h5", {"analysis.phi=3", "analysis.srt_layers=[15,30]"});
  EXPECT_EQ(a.field, "sigma_zz");
  EXPECT_EQ(a.phi, 3.0);
  EXPECT_EQ(a.srt_layers, (std::vector<int>{15, 30}));
  EXPECT_FALSE(a.fit_layers.has_value());
}

TEST(AnalysisSettings, ErrorsNameTheKey) {
  try {
    load_analysis_settings("", "run.h5", {"analysis.noise_floor=2"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "analysis.noise_floor");
    EXPECT_EQ(e.file(), "run.h5");
  }
  EXPECT_THROW(load_analysis_settings("", "run.h5", {"run.duration=1"}), InputError);
  EXPECT_THROW(load_analysis_settings("", "run.h5", {"analysis.fit_layers=[1]"}), InputError);
  EXPECT_THROW(load_analysis_settings("", "run.h5", {"analysis.windw=1"}), InputError);
}

TEST(AnalysisSettings, AnInputFileMayCarryThem) {
  // The run's own input accepts [analysis], and the table does not fix the trajectory.
  const std::string a = trajectory_toml("[analysis]\nphi = 2.0\n[run]\nduration = 1e-3\n");
  EXPECT_EQ(a.find("analysis"), std::string::npos);
}

}  // namespace
}  // namespace granwave
