// Bad input, seen from outside: `granwave run` exits with status 2, prints one line
// `granwave: input error: FILE:LINE: key 'KEY': problem` naming the file, the line (when the
// value came from the file) and the key, and leaves no output file that claims to be
// complete. One test per kind of error.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace granwave::cli_test {
namespace {

// A bad-input case written into the reference input: `line` is replaced by `replacement`,
// and the error must point at `key` on the line `key_line` of the written file.
struct FileCase {
  std::string name;
  std::string line;
  std::string replacement;
  std::string key;
  std::string key_line;  // the line of the written file the error must point at
  std::string problem;   // a fragment of the problem text
};

void PrintTo(const FileCase& c, std::ostream* os) { *os << c.name; }

// Writes the case's input, runs it and checks the contract. Returns the outcome for further
// checks.
Outcome expect_file_case(const FileCase& c) {
  const TempDir dir;
  const std::string text = with_line(reference_input(), c.line, c.replacement);
  const std::string input = dir.write("in.toml", text);
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out});
  EXPECT_INPUT_ERROR(o, dir, out, input, line_number(text, c.key_line), c.key);
  EXPECT_TRUE(Contains(o.err, c.problem)) << o;
  return o;
}

// ---------------------------------------------------------------------------------------
// The file itself.

TEST(CliInputErrors, MissingInputFile) {
  const TempDir dir;
  const std::string input = dir.path("no-such-input.toml");
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out});
  EXPECT_EQ(o.status, 2) << o;
  // No line and no key exist for a file that cannot be opened: the message names the file.
  EXPECT_TRUE(Contains(o.err, "granwave: input error: " + input + ": cannot open input file"));
  EXPECT_TRUE(Contains(o.err, "No such file or directory"));
  expect_no_complete_output(dir, out);
}

TEST(CliInputErrors, InputIsADirectory) {
  const TempDir dir;
  const std::string input = dir.path("a-directory.toml");
  std::filesystem::create_directories(input);
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "granwave: input error: " + input + ": cannot open input file"));
  expect_no_complete_output(dir, out);
}

TEST(CliInputErrors, TomlSyntaxErrorNamesTheLine) {
  const TempDir dir;
  const std::string text = with_line(reference_input(), "ny = 4", "ny = = 4");
  const std::string input = dir.write("in.toml", text);
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "granwave: input error: " + input + ":" +
                                  std::to_string(line_number(text, "ny = = 4")) +
                                  ": TOML syntax error"));
  expect_no_complete_output(dir, out);
}

TEST(CliInputErrors, RepeatedKeyIsASyntaxErrorAtTheRepeat) {
  const TempDir dir;
  const std::string text = with_line(reference_input(), "kn = 1.0e5", "kn = 1.0e5\nkn = 2.0e5");
  const std::string input = dir.write("in.toml", text);
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "granwave: input error: " + input + ":" +
                                  std::to_string(line_number(text, "kn = 2.0e5")) +
                                  ": TOML syntax error"));
  EXPECT_TRUE(Contains(o.err, "kn")) << o;
  expect_no_complete_output(dir, out);
}

// ---------------------------------------------------------------------------------------
// Unknown keys.

TEST(CliInputErrors, UnknownKeyInFile) {
  const Outcome o = expect_file_case({"unknown key", "kn = 1.0e5", "kn = 1.0e5\nknn = 2.0e5",
                                      "contact.knn", "knn = 2.0e5", "unknown key"});
  EXPECT_TRUE(Contains(o.err, "did you mean 'contact.kn'?")) << o;
}

TEST(CliInputErrors, UnknownTableInFile) {
  expect_file_case({"unknown table", "[contact]", "[contakt]", "contakt", "[contakt]",
                    "unknown table; did you mean 'contact'?"});
}

TEST(CliInputErrors, UnknownKeyViaSet) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--set", "contact.kx=3", "--out", out});
  // No file line: the message points at the --set instead.
  EXPECT_INPUT_ERROR(o, dir, out, input, 0, "contact.kx");
  EXPECT_TRUE(Contains(o.err, "unknown key")) << o;
  EXPECT_TRUE(Contains(o.err, "(from --set contact.kx=3)")) << o;
}

TEST(CliInputErrors, SetWithoutEqualsSign) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--set", "packing.nx", "--out", out});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "--set packing.nx: expected key=value")) << o;
  expect_no_complete_output(dir, out);
}

// ---------------------------------------------------------------------------------------
// Wrong types.

TEST(CliInputErrors, StringWhereANumberIsExpected) {
  expect_file_case({"string for number", "kn = 1.0e5", "kn = \"1.0e5\"", "contact.kn",
                    "kn = \"1.0e5\"", "expected a number, got string \"1.0e5\""});
}

TEST(CliInputErrors, FloatWhereAnIntegerIsExpected) {
  expect_file_case({"float for integer", "nx = 4", "nx = 4.0", "packing.nx", "nx = 4.0",
                    "expected an integer, got floating-point 4"});
}

TEST(CliInputErrors, WrongTypeViaSet) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  const std::string out = dir.path("out.h5");
  // A bare word is read as a string, which contact.kn cannot be.
  const Outcome o = run_granwave(dir, {"run", input, "--set", "contact.kn=stiff", "--out", out});
  EXPECT_INPUT_ERROR(o, dir, out, input, 0, "contact.kn");
  EXPECT_TRUE(Contains(o.err, "expected a number, got string \"stiff\"")) << o;
  EXPECT_TRUE(Contains(o.err, "(from --set contact.kn=stiff)")) << o;
}

// ---------------------------------------------------------------------------------------
// Out of range.

class CliOutOfRange : public ::testing::TestWithParam<FileCase> {};

TEST_P(CliOutOfRange, NamesKeyAndLine) { expect_file_case(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Rules, CliOutOfRange,
    ::testing::Values(FileCase{"nx_zero", "nx = 4", "nx = 0", "packing.nx", "nx = 0",
                               "must be >= 1, got integer 0"},
                      FileCase{"kn_negative", "kn = 1.0e5", "kn = -1", "contact.kn", "kn = -1",
                               "must be > 0, got integer -1"},
                      // mu_d > mu_s: the rule is stated on mu_s ("must be >= contact.mu_d").
                      FileCase{"mu_d_above_mu_s", "kt = 0.0", "kt = 0.0\nmu_s = 0.3\nmu_d = 0.4",
                               "contact.mu_s", "mu_s = 0.3", "must be >= contact.mu_d (0.4)"},
                      FileCase{"density_zero", "density = 2000.0", "density = 0.0",
                               "particles.density", "density = 0.0", "must be > 0"},
                      FileCase{"one_layer", "layers = 200", "layers = 1", "packing.layers",
                               "layers = 1", "must be >= 2"},
                      FileCase{"overlap_above_radius", "overlap = 1.0e-6", "overlap = 2.0e-3",
                               "packing.overlap", "overlap = 2.0e-3", "must be < packing.radius"},
                      FileCase{"fixed_layer_outside", "fixed_layers = [0, -1]",
                               "fixed_layers = [0, 200]", "packing.fixed_layers",
                               "fixed_layers = [0, 200]", "entry 200 is outside"},
                      FileCase{"source_layer_outside", "layer = 1", "layer = 200", "source.layer",
                               "layer = 200", "must lie in [0, 199]"},
                      FileCase{"duration_negative", "duration = 2.0e-5", "duration = -1.0",
                               "run.duration", "duration = -1.0", "must be > 0"},
                      FileCase{"interval_below_dt", "interval = 1.0e-6", "interval = 1.0e-7",
                               "output.interval", "interval = 1.0e-7", "must be >= run.dt"}),
    [](const ::testing::TestParamInfo<FileCase>& info) { return info.param.name; });

TEST(CliInputErrors, OutOfRangeViaSet) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--set", "packing.nx=0", "--out", out});
  EXPECT_INPUT_ERROR(o, dir, out, input, 0, "packing.nx");
  EXPECT_TRUE(Contains(o.err, "must be >= 1, got integer 0 (from --set packing.nx=0)")) << o;
}

// ---------------------------------------------------------------------------------------
// Enumerations.

class CliBadEnum : public ::testing::TestWithParam<FileCase> {};

TEST_P(CliBadEnum, ListsTheAllowedValues) { expect_file_case(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Enums, CliBadEnum,
    ::testing::Values(
        FileCase{"contact_normal", "normal = \"linear\"", "normal = \"foo\"", "contact.normal",
                 "normal = \"foo\"",
                 "must be one of \"linear\", \"hertz\", \"luding\", got string \"foo\""},
        FileCase{"packing_type", "type = \"fcc\"", "type = \"hcp\"", "packing.type",
                 "type = \"hcp\"", "must be one of \"fcc\", \"file\", \"random_loose\""},
        FileCase{"source_type", "type = \"velocity_pulse\"", "type = \"hammer\"", "source.type",
                 "type = \"hammer\"", "must be one of \"velocity_pulse\""},
        FileCase{"periodic_axis", "periodic = [\"x\", \"y\"]", "periodic = [\"x\", \"w\"]",
                 "packing.periodic", "periodic = [\"x\", \"w\"]",
                 "entries must be \"x\", \"y\" or \"z\""}),
    [](const ::testing::TestParamInfo<FileCase>& info) { return info.param.name; });

// ---------------------------------------------------------------------------------------
// Packing files, and features the parser accepts but `run` does not provide yet.

TEST(CliInputErrors, MissingPackingFile) {
  const TempDir dir;
  const std::string packing = dir.path("no-such-packing.h5");
  const std::string path_line = "path = \"" + packing + "\"";
  const std::string text =
      with_line(reference_input(), "type = \"fcc\"", "type = \"file\"\n" + path_line);
  const std::string input = dir.write("in.toml", text);
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out});
  EXPECT_INPUT_ERROR(o, dir, out, input, line_number(text, path_line), "packing.path");
  EXPECT_TRUE(Contains(o.err, "must name an existing packing file")) << o;
  EXPECT_TRUE(Contains(o.err, packing)) << o;
}

TEST(CliInputErrors, PackingPathRequiredForTypeFile) {
  // Reported at packing.type's line: that is the line that asked for a path.
  expect_file_case({"no path", "type = \"fcc\"", "type = \"file\"", "packing.path",
                    "type = \"file\"", "is required when packing.type = \"file\""});
}

TEST(CliInputErrors, PackingPathThatIsNotAPackingFile) {
  const TempDir dir;
  const std::string packing = dir.write("packing.h5", "placeholder, not HDF5");
  const std::string text =
      with_line(reference_input(), "type = \"fcc\"", "type = \"file\"\npath = \"" + packing + "\"");
  const std::string input = dir.write("in.toml", text);
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(
      o.err, located(input, line_number(text, "path = \"" + packing + "\""), "packing.path")))
      << o;
  EXPECT_TRUE(Contains(o.err, packing)) << o;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_TRUE(std::filesystem::exists(packing));  // the input packing is left alone
}

TEST(CliInputErrors, RandomLooseSpacingThatLetsParticlesTouch) {
  expect_file_case({"random_loose spacing", "type = \"fcc\"",
                    "type = \"random_loose\"\nlattice_spacing = 1.9e-3", "packing.lattice_spacing",
                    "lattice_spacing = 1.9e-3", "must be > 0.002 m, the largest diameter"});
}

TEST(CliInputErrors, RandomLoosePeriodicSideShorterThanTheInteractionRange) {
  // One site across x: 2.2 mm of periodic box against twice the 2.1 mm interaction range.
  const TempDir dir;
  std::string text = with_line(reference_input(), "type = \"fcc\"", "type = \"random_loose\"");
  text = with_line(text, "nx = 4", "nx = 1");
  const std::string input = dir.write("in.toml", text);
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out});
  EXPECT_INPUT_ERROR(o, dir, out, input, line_number(text, "nx = 1"), "packing.nx");
  EXPECT_TRUE(Contains(o.err,
                       "the periodic box along x (0.0022 m) is shorter than twice the "
                       "interaction range (0.0042 m)"))
      << o;
}

TEST(CliInputErrors, SourceWallCosineNeedsAPeriod) {
  expect_file_case({"wall_cosine without period", "type = \"velocity_pulse\"",
                    "type = \"wall_cosine\"", "source.period", "type = \"wall_cosine\"",
                    "is required for source.type = \"wall_cosine\""});
}

TEST(CliInputErrors, StandingWaveNeedsModes) {
  expect_file_case({"standing_wave without modes", "type = \"velocity_pulse\"",
                    "type = \"standing_wave\"", "source.modes", "type = \"standing_wave\"",
                    "must list at least one mode number"});
}

// ---------------------------------------------------------------------------------------
// Checks made when the run is set up (src/simulation/setup.cpp).

// The reference contact (kn = 1e5 N/m, a = 1 mm, rho = 2000 kg/m^3) lasts t_c = 2.03e-5 s,
// so dt = 5e-6 s is above t_c/10. The interval is a multiple of dt so that only the time-step
// guard objects.
constexpr const char* kLargeDt = "dt = 5.0e-6";
constexpr const char* kIntervalForLargeDt = "interval = 1.0e-5";

std::string large_dt_input() {
  return with_line(with_line(reference_input(), "dt = 2.0e-7", kLargeDt), "interval = 1.0e-6",
                   kIntervalForLargeDt);
}

TEST(CliSetupErrors, TimeStepAboveTenthOfContactDuration) {
  const TempDir dir;
  const std::string text = large_dt_input();
  const std::string input = dir.write("in.toml", text);
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out});
  EXPECT_INPUT_ERROR(o, dir, out, input, line_number(text, kLargeDt), "run.dt");
  EXPECT_TRUE(Contains(o.err, "exceeds t_c/10 = 2.033")) << o;
  EXPECT_TRUE(Contains(o.err, "run.allow_large_dt = true")) << o;
}

TEST(CliSetupErrors, TimeStepAboveGuardViaSet) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(
      dir, {"run", input, "--set", "run.dt=5e-6", "--set", "output.interval=1e-5", "--out", out});
  EXPECT_INPUT_ERROR(o, dir, out, input, 0, "run.dt");
  EXPECT_TRUE(Contains(o.err, "exceeds t_c/10")) << o;
}

TEST(CliSetupErrors, AllowLargeDtAcceptsTheSameTimeStep) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", large_dt_input());
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--set", "run.allow_large_dt=true", "--set",
                                       "run.duration=2e-5", "--out", out});
  ASSERT_EQ(o.status, 0) << o;
  ASSERT_TRUE(std::filesystem::exists(out)) << o;
  const RunFileContents run = read_run_file(out);
  EXPECT_TRUE(run.complete);
  EXPECT_EQ(run.perf.steps, 4);  // 2e-5 s in steps of 5e-6 s
  EXPECT_EQ(stored_value(run.input_toml, "run", "allow_large_dt"), "true");
}

TEST(CliSetupErrors, OutputIntervalNotAMultipleOfDt) {
  expect_file_case({"interval 1.5 dt", "interval = 1.0e-6", "interval = 3.0e-7", "output.interval",
                    "interval = 3.0e-7", "is not a whole number of steps of dt = 2e-07 s"});
}

TEST(CliSetupErrors, PeriodicBoxTooSmallAlongX) {
  expect_file_case(
      {"nx = 2", "nx = 4", "nx = 2", "packing.nx", "nx = 2", "the periodic box along x"});
}

TEST(CliSetupErrors, PeriodicBoxTooSmallAlongYViaSet) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--set", "packing.ny=2", "--out", out});
  EXPECT_INPUT_ERROR(o, dir, out, input, 0, "packing.ny");
  EXPECT_TRUE(Contains(o.err, "the periodic box along y")) << o;
}

TEST(CliSetupErrors, PeriodicZNeedsAnEvenNumberOfLayers) {
  const TempDir dir;
  const std::string text = with_line(
      with_line(reference_input(), "periodic = [\"x\", \"y\"]", "periodic = [\"x\", \"y\", \"z\"]"),
      "layers = 200", "layers = 199");
  const std::string input = dir.write("in.toml", text);
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out});
  EXPECT_INPUT_ERROR(o, dir, out, input, line_number(text, "layers = 199"), "packing.layers");
  EXPECT_TRUE(Contains(o.err, "even number of layers")) << o;
}

}  // namespace
}  // namespace granwave::cli_test
