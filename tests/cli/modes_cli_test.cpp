// `granwave modes` from the outside: a mode file with the rates printed, and usage and
// input errors with exit status 2 and no output.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_support.hpp"
#include "granwave/io/hdf5_io.hpp"

namespace granwave::cli_test {
namespace {

std::string modes_input() {
  return std::string(GRANWAVE_SOURCE_DIR) + "/inputs/standing_waves_poly.toml";
}

const std::vector<std::string> kSmall = {
    "--set", "packing.layers=20",    "--set", "run.duration=4e-5",
    "--set", "output.interval=1e-6", "--set", "modes.sets=[[2], [5]]"};

std::vector<std::string> with_small(std::vector<std::string> args) {
  args.insert(args.end(), kSmall.begin(), kSmall.end());
  return args;
}

TEST(ModesCli, WritesTheModeFileAndPrintsTheRates) {
  const TempDir dir;
  const std::string out = dir.path("m.h5");
  const Outcome o =
      run_granwave(dir, with_small({"modes", modes_input(), "--realizations", "2", "--out", out}));
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, "realization 2 of 2")) << o;
  EXPECT_TRUE(Contains(o.out, "c_hat = ")) << o;
  EXPECT_TRUE(Contains(o.out, "c_hat per packing: mean")) << o;
  const h5::ScopedErrorSilence silence;
  const h5::File file = h5::open_file(out, H5F_ACC_RDONLY);
  EXPECT_EQ(h5::read_string_attribute(file.get(), "kind"), "granwave_modes");
  EXPECT_EQ(h5::read_int64_attribute(file.get(), "complete"), 1);
  const h5::Group modes = h5::open_group(file.get(), "modes");
  const h5::Group growth = h5::open_group(modes.get(), "linear_growth");
  EXPECT_GT(h5::read_double_attribute(growth.get(), "c_hat"), 0.0);
}

TEST(ModesCli, UsageAndInputErrors) {
  const TempDir dir;
  const std::string out = dir.path("m.h5");
  const Outcome no_count = run_granwave(dir, {"modes", modes_input(), "--out", out});
  EXPECT_EQ(no_count.status, 2) << no_count;
  EXPECT_TRUE(Contains(no_count.err, "--realizations")) << no_count;
  const Outcome no_out = run_granwave(dir, {"modes", modes_input(), "--realizations", "1"});
  EXPECT_EQ(no_out.status, 2) << no_out;
  const Outcome pulse =
      run_granwave(dir, with_small({"modes", modes_input(), "--realizations", "1", "--out", out,
                                    "--set", "source.type=velocity_pulse"}));
  EXPECT_EQ(pulse.status, 2) << pulse;
  EXPECT_TRUE(Contains(pulse.err, "key 'source.type'")) << pulse;
  const Outcome bad_set = run_granwave(dir, {"modes", modes_input(), "--realizations", "1", "--out",
                                             out, "--set", "modes.sets=[[0]]"});
  EXPECT_EQ(bad_set.status, 2) << bad_set;
  EXPECT_TRUE(Contains(bad_set.err, "key 'modes.sets'")) << bad_set;
  EXPECT_FALSE(std::filesystem::exists(out));
  const Outcome help = run_granwave(dir, {"modes", "--help"});
  EXPECT_EQ(help.status, 0) << help;
  EXPECT_TRUE(Contains(help.out, "usage: granwave modes")) << help;
}

}  // namespace
}  // namespace granwave::cli_test
