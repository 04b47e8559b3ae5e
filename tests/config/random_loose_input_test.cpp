// The keys of packing.type = "random_loose" and of Gaussian radii: read, recorded only where
// they apply, and every bad value reported against its own key and line.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "config/temp_input.hpp"
#include "granwave/config/input.hpp"

namespace granwave {
namespace {

using test_support::Contains;
using test_support::load_error;
using test_support::StartsWith;
using test_support::TempDir;

// Thesis 4.2's loose start at a 5 um mean radius.
const char* const kLooseGaussian = R"([packing]
type = "random_loose"
radius = 5.0e-6
lattice_spacing = 1.6e-5
velocity_std = 0.02
velocity_seed = 9
[packing.polydispersity]
distribution = "gaussian"
std_dev = 0.7213e-6
min_radius = 3.0e-6
max_radius = 7.5e-6
seed = 4
)";

TEST(RandomLooseInput, KeysAreReadAndRecorded) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", kLooseGaussian));
  const PackingInput& p = in.packing;
  EXPECT_EQ(p.type, "random_loose");
  ASSERT_TRUE(p.lattice_spacing.has_value());
  EXPECT_EQ(*p.lattice_spacing, 1.6e-5);
  EXPECT_EQ(p.velocity_std, 0.02);
  EXPECT_EQ(p.velocity_seed, 9u);
  EXPECT_EQ(p.polydispersity.distribution, "gaussian");
  EXPECT_EQ(p.polydispersity.std_dev, 0.7213e-6);
  EXPECT_EQ(p.polydispersity.min_radius, 3.0e-6);
  EXPECT_EQ(p.polydispersity.max_radius, 7.5e-6);
  for (const char* key :
       {"lattice_spacing", "velocity_std", "velocity_seed", "std_dev", "min_radius", "max_radius"})
    EXPECT_NE(in.toml_text.find(key), std::string::npos) << key << " in " << in.toml_text;
  // The record reads back to the same input.
  const Input again = load_input(dir.write("again.toml", in.toml_text));
  EXPECT_EQ(again.toml_text, in.toml_text);
}

TEST(RandomLooseInput, OtherTypesAndRadiiRecordNoneOfTheNewKeys) {
  const TempDir dir;
  // An FCC bar's record stays what it was before the keys existed (so --resume of older run
  // files still matches), and a uniform table records no gaussian key.
  const Input fcc =
      load_input(dir.write("fcc.toml", "[packing.polydispersity]\nhalf_width = 1e-6\n"));
  for (const char* key :
       {"lattice_spacing", "velocity_std", "velocity_seed", "std_dev", "min_radius", "max_radius"})
    EXPECT_EQ(fcc.toml_text.find(key), std::string::npos) << key << " in " << fcc.toml_text;
  // Keys of the distribution not chosen are ignored, as the contact laws' are.
  const Input uniform = load_input(
      dir.write("uniform.toml",
                "[packing]\ntype = \"random_loose\"\n[packing.polydispersity]\nstd_dev = -1.0\n"));
  EXPECT_EQ(uniform.toml_text.find("std_dev"), std::string::npos) << uniform.toml_text;
  EXPECT_NE(uniform.toml_text.find("velocity_std"), std::string::npos) << uniform.toml_text;
}

struct LooseCase {
  std::string toml;  // the bad key is on `line`
  int line;
  const char* key;
  const char* message;
  std::string bad_line;  // names the case
};

// kLooseGaussian with the line holding `key = ` replaced by `line_text`.
LooseCase with(const std::string& key, const std::string& line_text, const char* full_key,
               const char* message) {
  std::string text = kLooseGaussian;
  const std::size_t at = text.find("\n" + key + " = ") + 1;
  text.replace(at, text.find('\n', at) - at, line_text);
  int line = 1;
  for (std::size_t k = 0; k < at; ++k) line += text[k] == '\n';
  return {text, line, full_key, message, line_text};
}

// Names the case in test listings by its bad line, quotes dropped (the default prints its
// bytes, addresses included, which change from build to build).
void PrintTo(const LooseCase& c, std::ostream* os) {
  for (char ch : c.bad_line)
    if (ch != '"') *os << ch;
}

class RandomLooseRules : public ::testing::TestWithParam<LooseCase> {};

TEST_P(RandomLooseRules, AreReportedAgainstTheKey) {
  const TempDir dir;
  const LooseCase& c = GetParam();
  const InputError error = load_error(dir.write("in.toml", c.toml));
  EXPECT_EQ(error.key(), c.key) << error.what();
  EXPECT_EQ(error.line(), c.line) << error.what();
  EXPECT_TRUE(Contains(error.what(), c.message));
  const std::string at = error.file() + ":" + std::to_string(c.line) + ": key '" + c.key + "': ";
  EXPECT_TRUE(StartsWith(error.what(), at));
}

INSTANTIATE_TEST_SUITE_P(
    Input, RandomLooseRules,
    ::testing::Values(
        with("lattice_spacing", "lattice_spacing = 1.5e-5", "packing.lattice_spacing",
             "must be > 1.5e-05 m, the largest diameter the radii allow"),
        with("velocity_std", "velocity_std = -0.1", "packing.velocity_std", "must be >= 0"),
        with("velocity_seed", "velocity_seed = -2", "packing.velocity_seed", "must be >= 0"),
        with("std_dev", "std_dev = 0.0", "packing.polydispersity.std_dev", "must be > 0"),
        with("std_dev", "std_dev = 2.0e-4", "packing.polydispersity.std_dev",
             "is too wide for the cut [3e-06, 7.5e-06] m: only 0.89"),
        with("min_radius", "min_radius = 5.0e-6", "packing.polydispersity.min_radius",
             "must be < packing.radius (5e-06), the mean radius"),
        with("min_radius", "min_radius = 0.0", "packing.polydispersity.min_radius", "must be > 0"),
        with("max_radius", "max_radius = 4.0e-6", "packing.polydispersity.max_radius",
             "must be > packing.radius (5e-06), the mean radius"),
        with("distribution", "distribution = \"lognormal\"", "packing.polydispersity.distribution",
             "must be one of \"uniform\", \"gaussian\"")));

TEST(RandomLooseInput, GaussianKeysAreRequiredWithTheDistribution) {
  const TempDir dir;
  std::string text = kLooseGaussian;
  text.erase(text.find("std_dev"), text.find("min_radius") - text.find("std_dev"));
  const InputError error = load_error(dir.write("in.toml", text));
  EXPECT_EQ(error.key(), "packing.polydispersity.std_dev");
  EXPECT_EQ(error.line(), 8);  // where distribution = "gaussian" asked for it
  EXPECT_TRUE(
      Contains(error.what(), "is required for packing.polydispersity.distribution = \"gaussian\""));
}

TEST(RandomLooseInput, GaussianRadiiAreRefusedForTheFccBar) {
  const TempDir dir;
  const InputError error =
      load_error(dir.write("in.toml",
                           "[packing.polydispersity]\ndistribution = \"gaussian\"\nstd_dev = 1e-6\n"
                           "min_radius = 5e-4\nmax_radius = 2e-3\n"));
  EXPECT_EQ(error.key(), "packing.polydispersity.distribution");
  EXPECT_EQ(error.line(), 2);
  EXPECT_TRUE(Contains(error.what(), "\"gaussian\" needs packing.type = \"random_loose\""));
}

TEST(RandomLooseInput, LooseKeysAreRefusedForOtherTypes) {
  const TempDir dir;
  const InputError error =
      load_error(dir.write("in.toml", "[packing]\ntype = \"fcc\"\nlattice_spacing = 3e-3\n"));
  EXPECT_EQ(error.key(), "packing.lattice_spacing");
  EXPECT_EQ(error.line(), 3);
  EXPECT_TRUE(Contains(error.what(),
                       "is read only with packing.type = \"random_loose\", not with \"fcc\""));
}

TEST(RandomLooseInput, LooseKeysFromSetAreRefusedForOtherTypes) {
  const TempDir dir;
  const InputError error =
      load_error(dir.write("in.toml", "[packing]\ntype = \"fcc\"\n"), {"packing.velocity_std=0.1"});
  EXPECT_EQ(error.key(), "packing.velocity_std");
  EXPECT_EQ(error.line(), 0);
  EXPECT_TRUE(Contains(error.what(), "(from --set packing.velocity_std=0.1)"));
}

TEST(RandomLooseInput, DefaultSpacingNeedsNoKeyAndUniformRadiiBoundTheSpacing) {
  const TempDir dir;
  const std::string uniform =
      "[packing]\ntype = \"random_loose\"\nlattice_spacing = 2.1e-3\n"
      "[packing.polydispersity]\nhalf_width = 1e-4\n";
  const InputError error = load_error(dir.write("in.toml", uniform));
  EXPECT_EQ(error.key(), "packing.lattice_spacing");
  EXPECT_EQ(error.line(), 3);
  EXPECT_TRUE(Contains(error.what(), "must be > 0.0022 m"));
  const Input in = load_input(dir.write("ok.toml", "[packing]\ntype = \"random_loose\"\n"));
  EXPECT_FALSE(in.packing.lattice_spacing.has_value());
}

}  // namespace
}  // namespace granwave
