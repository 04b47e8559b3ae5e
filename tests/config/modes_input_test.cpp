// The [modes] table of `granwave modes`: mode sets, fields, the early sampling and the
// fit window, their defaults, their record in the effective input, and their errors.
#include <gtest/gtest.h>

#include "config/temp_input.hpp"
#include "granwave/config/input.hpp"

namespace granwave {
namespace {

using test_support::Contains;
using test_support::load_error;
using test_support::TempDir;

constexpr const char* kStandingWave = R"([packing]
layers = 40
periodic = ["x", "y", "z"]
fixed_layers = []
[source]
type = "standing_wave"
modes = [2]
)";

TEST(ModesInput, DefaultsAreOneSetFromTheSourceAndTheThesisWindow) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", kStandingWave));
  EXPECT_TRUE(in.modes.sets.empty());
  EXPECT_EQ(in.modes.fields, std::vector<std::string>{"v_z"});
  EXPECT_EQ(in.modes.early_steps, 100);
  EXPECT_EQ(in.modes.fit_first, 1);
  EXPECT_EQ(in.modes.fit_last, 50);
}

TEST(ModesInput, SetsAndFieldsAreReadAndRecorded) {
  const TempDir dir;
  const std::string file =
      dir.write("in.toml", std::string(kStandingWave) +
                               "[modes]\nsets = [[1], [4], [8, 10]]\nfields = [\"v_z\", \"u_z\"]\n"
                               "early_steps = 60\nfit_first = 5\nfit_last = 60\n");
  const Input in = load_input(file);
  EXPECT_EQ(in.modes.sets, (std::vector<std::vector<int>>{{1}, {4}, {8, 10}}));
  EXPECT_EQ(in.modes.fields, (std::vector<std::string>{"v_z", "u_z"}));
  EXPECT_EQ(in.modes.fit_first, 5);
  // The effective input reads back to the same settings.
  const Input again = load_input(dir.write("again.toml", in.toml_text));
  EXPECT_EQ(again.modes.sets, in.modes.sets);
  EXPECT_EQ(again.modes.fields, in.modes.fields);
  EXPECT_EQ(again.toml_text, in.toml_text);
  // --set takes nested arrays as well.
  const Input set = load_input(file, {"modes.sets=[[3, 5], [7]]"});
  EXPECT_EQ(set.modes.sets, (std::vector<std::vector<int>>{{3, 5}, {7}}));
}

TEST(ModesInput, BadSetsNameTheSetAndTheMode) {
  const TempDir dir;
  const std::string file = dir.write("in.toml", kStandingWave);
  InputError e = load_error(file, {"modes.sets=[[1], [25]]"});
  EXPECT_EQ(e.key(), "modes.sets");
  EXPECT_TRUE(Contains(e.what(), "set 2 has mode 25 outside [1, 20]"));
  e = load_error(file, {"modes.sets=[[3, 3]]"});
  EXPECT_TRUE(Contains(e.what(), "set 1 lists mode 3 twice"));
  e = load_error(file, {"modes.sets=[[2], []]"});
  EXPECT_TRUE(Contains(e.what(), "set 2 must list at least one mode number"));
  e = load_error(file, {"modes.sets=[2, 3]"});
  EXPECT_TRUE(Contains(e.what(), "expected an array of integer arrays"));
  e = load_error(file, {"modes.fields=[]"});
  EXPECT_EQ(e.key(), "modes.fields");
}

TEST(ModesInput, FitWindowLiesInTheEarlySamples) {
  const TempDir dir;
  const std::string file = dir.write("in.toml", kStandingWave);
  InputError e = load_error(file, {"modes.fit_last=120"});
  EXPECT_EQ(e.key(), "modes.fit_last");
  EXPECT_TRUE(Contains(e.what(), "must be <= modes.early_steps (100)"));
  e = load_error(file, {"modes.fit_first=50"});
  EXPECT_EQ(e.key(), "modes.fit_last");
  e = load_error(file, {"modes.early_steps=0"});
  EXPECT_EQ(e.key(), "modes.early_steps");
  e = load_error(dir.write("typo.toml", std::string(kStandingWave) + "[modes]\nfit_lats = 3\n"));
  EXPECT_EQ(e.key(), "modes.fit_lats");
}

TEST(ModesInput, TheTableDoesNotFixTheTrajectory) {
  const std::string t = trajectory_toml("[modes]\nfit_last = 20\n[run]\nduration = 1e-3\n");
  EXPECT_EQ(t.find("modes"), std::string::npos);
}

}  // namespace
}  // namespace granwave
