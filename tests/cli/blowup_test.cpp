// Runs that blow up (issue 15, case 5): each is either refused up front by the time-step
// guard (exit 2) or stopped by the run's self-monitor (exit 1, a diagnostic naming step,
// particle and quantity, and a readable run file with complete = 0 that says why). The
// bar is the reference input cut to 20 layers, so that every case takes a second or two;
// every command runs under `timeout`, as a monitor that misses a case would run on.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/cli_support.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/io/stop_record.hpp"

namespace granwave::cli_test {
namespace {

constexpr int kTimeoutSeconds = 60;

// The reference input with 20 layers (an uneven split over 3 ranks) and each line of
// `changes` ({line, replacement}) applied.
std::string small_bar(const std::vector<std::pair<std::string, std::string>>& changes = {}) {
  std::string text = with_line(reference_input(), "layers = 200", "layers = 20");
  for (const auto& [line, replacement] : changes) text = with_line(text, line, replacement);
  return text;
}

// `granwave ARGS...` on `ranks` processes (1: no launcher) under timeout, in `dir`.
Outcome run_job(const TempDir& dir, int ranks, const std::vector<std::string>& args) {
  std::string launcher = "timeout " + std::to_string(kTimeoutSeconds);
  if (ranks > 1)
    launcher += " env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " +
                shell_quote(GRANWAVE_MPIEXEC) + " -n " + std::to_string(ranks) + " --oversubscribe";
  return run_launched(dir, launcher, args);
}

// A run the monitor must stop: exit 1, `diagnostic` on stderr and in the log, nothing at
// --out, and the staged run file (OUT.partial) readable, complete = 0, with the same message
// as its `stopped` attribute.
// Returns the message line.
std::string expect_stopped(const TempDir& dir, const std::string& input, int ranks,
                           const std::string& diagnostic) {
  const std::string in = dir.write("in.toml", input), out = dir.path("run.h5");
  const Outcome o = run_job(dir, ranks, {"run", in, "--out", out});
  EXPECT_EQ(o.status, 1) << o;
  EXPECT_TRUE(Contains(o.err, "granwave: " + diagnostic)) << o;
  EXPECT_TRUE(Contains(read_text(dir.path("run.log")), "granwave: " + diagnostic));
  EXPECT_FALSE(fs::exists(out)) << "a stopped run is never moved to --out";
  const std::string staged = out + ".partial";
  const RunFileContents file = read_run_file(staged);  // readable
  EXPECT_FALSE(file.complete);
  // A stop at step 0 comes before sample 0; a later one after the samples before it.
  EXPECT_EQ(file.time.empty(), diagnostic.starts_with("run stopped at step 0 ")) << o;
  const auto reason = read_stop_reason(staged);
  EXPECT_TRUE(reason.has_value());
  const std::size_t at = o.err.find("granwave: run stopped at step ");
  const std::string line =
      at == std::string::npos ? "" : o.err.substr(at + 10, o.err.find('\n', at) - at - 10);
  EXPECT_EQ(reason.value_or(""), line);
  return line;
}

// A run the time-step guard must refuse: exit 2 naming `key`, no output claiming complete.
void expect_refused(const std::string& input, const std::string& key) {
  TempDir dir;
  const std::string in = dir.write("in.toml", input), out = dir.path("run.h5");
  const Outcome o = run_job(dir, 1, {"run", in, "--out", out});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "key '" + key + "'")) << o;
  EXPECT_TRUE(Contains(o.err, "unstable") || Contains(o.err, "automatic time step")) << o;
  expect_no_complete_output(dir, out, {in});
}

TEST(Blowup, StrongDampersAreRefusedByTheTimeStepGuard) {
  expect_refused(small_bar({{"gamma_n = 0.0", "gamma_n = 30.0"}}), "contact.gamma_n");
  expect_refused(small_bar({{"gamma_n = 0.0", "gamma_n = 1.0e3"}}), "contact.gamma_n");
  expect_refused(small_bar({{"[output]", "[background]\ngamma_b = 1.0e3\n\n[output]"}}),
                 "background.gamma_b");
  expect_refused(small_bar({{"[output]",
                             "[relax]\nenabled = true\nmax_time = 1.0e-4\ngamma_b = 1.0e3\n\n"
                             "[output]"}}),
                 "relax.gamma_b");
}

TEST(Blowup, HugeStiffnessWithAnAutomaticStepIsRefused) {
  expect_refused(small_bar({{"kn = 1.0e5", "kn = 1.0e300"}, {"dt = 2.0e-7", ""}}), "contact.kn");
}

TEST(Blowup, SourceVelocityOf1e300StopsAtTheStart) {
  TempDir dir;
  expect_stopped(dir, small_bar({{"velocity = [0.0, 0.0, 0.01]", "velocity = [0.0, 0.0, 1e300]"}}),
                 1,
                 "run stopped at step 0 (t = 0 s): distance |v| dt moved in one step of "
                 "particle 16 = 2e+293 m exceeds 0.0001 m");
}

TEST(Blowup, RadiusOf1e300Stops) {
  TempDir dir;
  expect_stopped(dir, small_bar({{"radius = 1.0e-3", "radius = 1.0e300"}}), 1,
                 "run stopped at step 0 (t = 0 s): ");
}

TEST(Blowup, AKickOf1000MetresPerSecondStopsBeforeParticlesPassThrough) {
  TempDir dir;
  expect_stopped(dir, small_bar({{"velocity = [0.0, 0.0, 0.01]", "velocity = [0.0, 0.0, 1e3]"}}), 1,
                 "run stopped at step 0 (t = 0 s): distance |v| dt moved in one step of "
                 "particle 16 = 0.0002 m exceeds 0.0001 m");
}

TEST(Blowup, AThreeMillimetreLayerShiftIsAnOverlap) {
  TempDir dir;
  expect_stopped(dir,
                 small_bar({{"type = \"velocity_pulse\"", "type = \"layer_shift\""},
                            {"velocity = [0.0, 0.0, 0.01]", "displacement = [0.0, 0.0, 3.0e-3]"}}),
                 1, "run stopped at step 0 (t = 0 s): overlap / smaller radius of particle ");
}

std::string large_step() {
  return small_bar({{"dt = 2.0e-7", "dt = 1.0e-5\nallow_large_dt = true"},
                    {"duration = 2.0e-5", "duration = 1.0e-3"},
                    {"interval = 1.0e-6", "interval = 1.0e-5"}});
}

TEST(Blowup, AllowLargeDtStopsWithTheSameDiagnosticOnAnyRankCount) {
  TempDir one;
  const std::string serial = expect_stopped(one, large_step(), 1, "run stopped at step ");
  for (int ranks : {2, 3, 4}) {
    TempDir dir;
    EXPECT_EQ(expect_stopped(dir, large_step(), ranks, "run stopped at step "), serial)
        << ranks << " ranks";
  }
}

TEST(Blowup, AStoppedRunIsNotResumed) {
  TempDir dir;
  const std::string input =
      with_line(large_step(), "progress = false", "progress = false\ncheckpoint_every = 1");
  expect_stopped(dir, input, 1, "run stopped at step ");
  const Outcome o =
      run_job(dir, 1, {"run", dir.path("in.toml"), "--out", dir.path("run.h5"), "--resume"});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "holds a run that its monitor stopped")) << o;
  EXPECT_FALSE(read_run_file(dir.path("run.h5.partial")).complete);
  EXPECT_FALSE(fs::exists(dir.path("run.h5")));
}

TEST(Blowup, ARelaxationThatBlowsUpStopsWithoutARunFile) {
  TempDir dir;
  const std::string input =
      with_line(large_step(), "[output]",
                "[relax]\nenabled = true\nmax_time = 0.05\ngamma_b = 0.1\n\n[output]");
  const std::string in = dir.write("in.toml", input), out = dir.path("run.h5");
  const Outcome o = run_job(dir, 3, {"run", in, "--out", out});
  EXPECT_EQ(o.status, 1) << o;
  EXPECT_TRUE(Contains(o.err, "granwave: relaxation stopped at step ")) << o;
  expect_no_complete_output(dir, out, {in});
}

}  // namespace
}  // namespace granwave::cli_test
