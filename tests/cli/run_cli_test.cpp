// The command line itself: usage errors exit 2 with the usage text (the subcommand's once
// it is known, else the main one), --help exits 0, and a
// short valid run of the reference input exits 0 and leaves a complete run file whose
// stored input carries the --set overrides.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace granwave::cli_test {
namespace {

const std::string kMainUsage = "usage: granwave SUBCOMMAND [options]";
const std::string kRunUsage = "usage: granwave run INPUT.toml [--out FILE.h5] [--set key=value]...";

std::string reference_input_path() {
  return std::string(GRANWAVE_SOURCE_DIR) + "/inputs/fcc_p_wave.toml";
}

// ---------------------------------------------------------------------------------------
// Usage errors.

void expect_usage_error(const std::vector<std::string>& args, const std::string& problem,
                        const std::string& usage = kRunUsage) {
  const TempDir dir;
  const Outcome o = run_granwave(dir, args);
  EXPECT_TRUE(o.exited) << o;
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "granwave: usage error: " + problem));
  EXPECT_TRUE(Contains(o.err, usage));
  expect_no_complete_output(dir, dir.path("out.h5"));
}

TEST(CliUsage, UnknownOption) {
  expect_usage_error({"run", reference_input_path(), "--bogus"}, "unknown option '--bogus'");
  expect_usage_error({"run", reference_input_path(), "--otu", "x.h5"},
                     "unknown option '--otu'; did you mean '--out'?");
}

TEST(CliUsage, NoInputFile) { expect_usage_error({"run"}, "run needs an INPUT.toml"); }

TEST(CliUsage, NoInputFileButOptions) {
  expect_usage_error({"run", "--set", "run.duration=2e-5"}, "run needs an INPUT.toml");
}

TEST(CliUsage, UnknownSubcommand) {
  expect_usage_error({"frobnicate"}, "unknown subcommand 'frobnicate'", kMainUsage);
  expect_usage_error({"rn"}, "unknown subcommand 'rn'; did you mean 'run'?", kMainUsage);
}

TEST(CliUsage, NoSubcommand) { expect_usage_error({}, "missing SUBCOMMAND", kMainUsage); }

TEST(CliUsage, TwoInputFiles) {
  expect_usage_error({"run", "a.toml", "b.toml"}, "more than one input file");
}

TEST(CliUsage, OptionWithoutItsValue) {
  expect_usage_error({"run", reference_input_path(), "--out"}, "--out needs a value");
  expect_usage_error({"run", reference_input_path(), "--set"}, "--set needs a value");
}

// ---------------------------------------------------------------------------------------
// Help.

TEST(CliHelp, MainHelpExitsZeroAndPrintsUsage) {
  const TempDir dir;
  for (const char* flag : {"--help", "-h"}) {
    const Outcome o = run_granwave(dir, {flag});
    EXPECT_EQ(o.status, 0) << o;
    EXPECT_TRUE(Contains(o.out, kMainUsage));
    EXPECT_TRUE(Contains(o.out, "run INPUT.toml"));
  }
}

TEST(CliHelp, RunHelpExitsZeroAndPrintsUsage) {
  const TempDir dir;
  const Outcome o = run_granwave(dir, {"run", "--help"});
  EXPECT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, kRunUsage));
  EXPECT_TRUE(Contains(o.out, "--set key=value"));
  EXPECT_TRUE(Contains(o.out, "--out FILE.h5"));
}

TEST(CliHelp, RunHelpWinsOverOtherArguments) {
  // --help with an input does not run anything.
  const TempDir dir;
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", reference_input_path(), "--out", out, "--help"});
  EXPECT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, kRunUsage));
  EXPECT_FALSE(std::filesystem::exists(out));
}

// ---------------------------------------------------------------------------------------
// A short valid run.

double stored_number(const std::string& toml, const std::string& table, const std::string& key) {
  const std::string text = stored_value(toml, table, key);
  EXPECT_FALSE(text.empty()) << "no " << table << "." << key << " in the stored input:\n" << toml;
  return text.empty() ? 0.0 : std::strtod(text.c_str(), nullptr);
}

TEST(CliRun, ShortReferenceRunIsCompleteAndStoresTheOverrides) {
  const TempDir dir;
  const std::string out = dir.path("sub/dir/p_wave.h5");  // parent directories are created
  const Outcome o =
      run_granwave(dir, {"run", reference_input_path(), "--set", "run.duration=2e-5", "--set",
                         "contact.gamma_t=0.25", "--set", "output.progress=false", "--out", out});
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, "granwave: wrote " + out));
  EXPECT_TRUE(Contains(o.out, "particle-steps per second"));

  ASSERT_TRUE(std::filesystem::exists(out)) << o;
  const RunFileContents run = read_run_file(out);
  EXPECT_TRUE(run.complete);
  EXPECT_EQ(run.mpi_ranks, 1);
  EXPECT_EQ(run.perf.particles, 3200);
  EXPECT_EQ(run.perf.steps, 100);   // 2e-5 s in steps of 2e-7 s
  EXPECT_EQ(run.time.size(), 21u);  // samples every 1e-6 s, both ends included

  // The stored input is the input after overrides, --out included.
  EXPECT_DOUBLE_EQ(stored_number(run.input_toml, "run", "duration"), 2e-5);
  EXPECT_DOUBLE_EQ(stored_number(run.input_toml, "contact", "gamma_t"), 0.25);
  EXPECT_EQ(stored_value(run.input_toml, "output", "progress"), "false");
  EXPECT_EQ(stored_value(run.input_toml, "output", "file"), out);
  // Keys that were not overridden keep the file's values.
  EXPECT_DOUBLE_EQ(stored_number(run.input_toml, "contact", "kn"), 1.0e5);
  EXPECT_DOUBLE_EQ(stored_number(run.input_toml, "run", "dt"), 2.0e-7);
  // The default output.file of the input was not written.
  EXPECT_FALSE(std::filesystem::exists(dir.path("results")));
}

TEST(CliRun, DefaultTimeStepIsFiftiethOfContactDurationDividingTheInterval) {
  // Without run.dt: t_c/50 = 4.07e-7 s for the reference contact, rounded down to
  // interval/3 = 3.33e-7 s so that a sample falls on every third step.
  const TempDir dir;
  std::string text = reference_input();
  text = with_line(text, "dt = 2.0e-7", "");
  const std::string input = dir.write("in.toml", text);
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out});
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, "60 steps of 3.333e-07 s"));
  const RunFileContents run = read_run_file(out);
  EXPECT_TRUE(run.complete);
  EXPECT_EQ(run.perf.steps, 60);
  EXPECT_EQ(run.time.size(), 21u);
}

TEST(CliRun, OutWinsOverOutputFileSetOnTheCommandLine) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  const std::string out = dir.path("from-out.h5");
  const Outcome o = run_granwave(
      dir, {"run", input, "--out", out, "--set", "output.file=" + dir.path("from-set.h5")});
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(claims_complete(out));
  EXPECT_FALSE(std::filesystem::exists(dir.path("from-set.h5")));
}

}  // namespace
}  // namespace granwave::cli_test
