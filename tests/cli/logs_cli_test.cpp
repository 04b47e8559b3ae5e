// Logs and timings from the outside (docs/user-guide.md "Logs and timings"): the log beside
// the output with the command, the effective input, the time step and the timing table;
// --log FILE and --log none; appending on --resume; /perf/timing; the time step printed
// before the run; stage progress of ensembles; counts in the singular where there is one.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"

namespace granwave::cli_test {
namespace {

std::vector<std::string> short_run(const std::string& input, const std::string& out) {
  return {"run", input, "--out", out, "--set", "packing.layers=30", "--set", "run.duration=2e-5"};
}

TEST(RunLog, BesideTheOutputWithInputTimeStepAndTimings) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  const Outcome o = run_granwave(dir, short_run(input, dir.path("sub/r.h5")));
  ASSERT_EQ(o.status, 0) << o;
  const std::string log = read_text(dir.path("sub/r.log"));
  EXPECT_TRUE(Contains(log, "command: granwave run ")) << log;
  EXPECT_TRUE(Contains(log, "--out " + dir.path("sub/r.h5"))) << log;
  for (const char* part :
       {"date: ", "host: ", "ranks: 1\n", "granwave 0.", "(git ", "SIMD: force pass on "})
    EXPECT_TRUE(Contains(log, part)) << part << "\n" << log;
  // The effective input, exactly as stored in the run file.
  const RunFileContents file = read_run_file(dir.path("sub/r.h5"));
  EXPECT_TRUE(Contains(log, "effective input (after --set):\n" + file.input_toml)) << log;
  EXPECT_TRUE(Contains(log, "dt = 2e-07 s (from run.dt; t_c = ")) << log;
  EXPECT_TRUE(Contains(log, "100 steps, 5 per sample")) << log;
  EXPECT_TRUE(Contains(log, "run: step 100/100 (100.0%)")) << log;  // the last progress line
  EXPECT_TRUE(Contains(log, "timing of the step loop, wall seconds over 1 rank:")) << log;
  for (const char* phase : {"\n  force ", "\n  neighbor ", "\n  communication ", "\n  output ",
                            "\n  other ", "\n  total "})
    EXPECT_TRUE(Contains(log, phase)) << phase << "\n" << log;
  EXPECT_TRUE(Contains(log, "wrote " + dir.path("sub/r.h5") + " (21 samples")) << log;
  // On the terminal: the time step before the run, the table and the summary after it.
  const std::size_t dt = o.out.find("granwave: dt = 2e-07 s");
  ASSERT_NE(dt, std::string::npos) << o;
  EXPECT_LT(dt, o.out.find("timing of the step loop")) << o;
  EXPECT_LT(o.out.find("timing of the step loop"), o.out.find("granwave: wrote ")) << o;
}

TEST(RunLog, TimingTableStoredInPerf) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  ASSERT_EQ(run_granwave(dir, short_run(input, dir.path("r.h5"))).status, 0);
  const RunFileContents file = read_run_file(dir.path("r.h5"));
  const std::vector<PhaseTiming>& rows = file.perf.timing;
  ASSERT_EQ(rows.size(), 6u);
  const char* names[] = {"force", "neighbor", "communication", "output", "other", "total"};
  double phases = 0.0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].phase, names[k]);
    EXPECT_LE(rows[k].min_seconds, rows[k].avg_seconds);
    EXPECT_LE(rows[k].avg_seconds, rows[k].max_seconds);
    if (k < 4) phases += rows[k].avg_seconds;
  }
  EXPECT_LE(phases, rows[5].avg_seconds * (1.0 + 1e-12));
  // One rank: its total is the loop that wall_seconds times.
  EXPECT_DOUBLE_EQ(rows[5].avg_seconds, file.perf.wall_seconds);
  EXPECT_EQ(file.perf.steps, 100);
}

TEST(RunLog, ElsewhereWithLogAndNoneWithLogNone) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  std::vector<std::string> args = short_run(input, dir.path("a.h5"));
  args.insert(args.end(), {"--log", dir.path("logs/mine.txt"), "--quiet"});
  const Outcome named = run_granwave(dir, args);
  ASSERT_EQ(named.status, 0) << named;
  EXPECT_TRUE(named.out.empty()) << named;  // --quiet: not even the time step
  EXPECT_TRUE(Contains(read_text(dir.path("logs/mine.txt")), "timing of the step loop"));
  EXPECT_FALSE(fs::exists(dir.path("a.log")));
  args = short_run(input, dir.path("b.h5"));
  args.insert(args.end(), {"--log", "none"});
  ASSERT_EQ(run_granwave(dir, args).status, 0);
  EXPECT_FALSE(fs::exists(dir.path("b.log")));
  EXPECT_FALSE(fs::exists(dir.path("none")));
  // A log that cannot be written stops the run before it starts.
  args = short_run(input, dir.path("c.h5"));
  args.insert(args.end(), {"--log", dir.path("a.h5/x.log")});
  const Outcome refused = run_granwave(dir, args);
  EXPECT_EQ(refused.status, 2) << refused;
  EXPECT_TRUE(Contains(refused.err, "--log: cannot write the log")) << refused;
  EXPECT_FALSE(fs::exists(dir.path("c.h5")));
}

TEST(RunLog, JsonKeepsStdoutOneObjectAndResumeAppends) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  std::vector<std::string> args = short_run(input, dir.path("r.h5"));
  args.insert(args.end(), {"--json", "--set", "output.checkpoint_every=5"});
  const Outcome first = run_granwave(dir, args);
  ASSERT_EQ(first.status, 0) << first;
  EXPECT_TRUE(nlohmann::json::parse(first.out).is_object()) << first;
  EXPECT_TRUE(Contains(first.err, "granwave: dt = 2e-07 s")) << first;
  args.insert(args.end(), {"--set", "run.duration=3e-5", "--resume"});
  const Outcome resumed = run_granwave(dir, args);
  ASSERT_EQ(resumed.status, 0) << resumed;
  const std::string log = read_text(dir.path("r.log"));
  const std::size_t separator = log.find("continued (--resume)");
  ASSERT_NE(separator, std::string::npos) << log;
  EXPECT_LT(log.find("command: "), separator);
  EXPECT_NE(log.find("command: ", separator), std::string::npos) << log;
  EXPECT_NE(log.find("run: step 50/50", separator), std::string::npos) << log;
}

TEST(RunLog, ResumeRefusalNamesTheKey) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  std::vector<std::string> args = short_run(input, dir.path("r.h5"));
  args.insert(args.end(), {"--set", "output.checkpoint_every=5"});
  ASSERT_EQ(run_granwave(dir, args).status, 0);
  args.insert(args.end(), {"--set", "contact.kn=2e5", "--resume"});
  const Outcome o = run_granwave(dir, args);
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "the input differs from the run being resumed")) << o;
  EXPECT_TRUE(Contains(o.err, "contact.kn = 1e+05 in the file, 2e+05 now")) << o;
}

TEST(RunLog, RelaxationProgressAndItsOwnTimingLine) {
  const TempDir dir;
  const std::string out = dir.path("p.h5");
  const Outcome o =
      run_granwave(dir, {"run", poly_input(), "--out", out, "--set", "packing.layers=12", "--set",
                         "run.duration=2e-5", "--set", "output.progress=false"});
  ASSERT_EQ(o.status, 0) << o;
  const std::string log = read_text(dir.path("p.log"));
  EXPECT_TRUE(Contains(log, "relax (fire): converged after ")) << log;  // the shipped method
  EXPECT_TRUE(Contains(log, "\n  relax ")) << log;
  EXPECT_TRUE(Contains(log, "(before the loop)")) << log;
  const RunFileContents file = read_run_file(out);
  ASSERT_EQ(file.perf.timing.size(), 7u);
  EXPECT_EQ(file.perf.timing.back().phase, "relax");
  EXPECT_GT(file.perf.timing.back().avg_seconds, 0.0);
}

TEST(StageProgress, EnsembleLinesWithEtaInTheLogAndSingularCounts) {
  const TempDir dir;
  const std::string out = dir.path("e.h5");
  const Outcome o =
      run_granwave(dir, {"ensemble", poly_input(), "--realizations", "1", "--out", out, "--set",
                         "packing.layers=12", "--set", "run.duration=5e-5"});
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, "(1 realization; this group ran 1, skipped 0)")) << o;
  EXPECT_TRUE(Contains(o.out, "; 1 of 1 here, elapsed ")) << o;
  EXPECT_TRUE(Contains(o.out, ", ETA 0.0 s")) << o;
  const std::string log = read_text(dir.path("e.log"));
  EXPECT_TRUE(Contains(log, "command: granwave ensemble ")) << log;
  EXPECT_TRUE(Contains(log, "granwave: realization 1 of 1 (seed ")) << log;
  EXPECT_TRUE(Contains(log, "wrote " + out + " (1 realization;")) << log;
  const Outcome bad = run_granwave(dir, {"ensemble", poly_input(), "--realizations", "2",
                                         "--ranks-per-realization", "2", "--out", out});
  EXPECT_TRUE(Contains(bad.err, "does not divide the job's 1 rank\n")) << bad;
}

TEST(StageProgress, RelaxLogsItsOutcome) {
  const TempDir dir;
  const std::string packing = dir.path("packing.h5");
  const Outcome o =
      run_granwave(dir, {"relax", poly_input(), "--out", packing, "--set", "packing.layers=12"});
  ASSERT_EQ(o.status, 0) << o;
  const std::string log = read_text(dir.path("packing.log"));
  EXPECT_TRUE(Contains(log, "effective input (after --set):\n")) << log;
  EXPECT_TRUE(Contains(log, "dt = ")) << log;
  EXPECT_TRUE(Contains(log, "relax (fire): converged after ")) << log;  // the shipped method
  EXPECT_TRUE(Contains(log, "force residual ")) << log;
  EXPECT_TRUE(Contains(log, " (target 1e-07), coordination number ")) << log;
  EXPECT_TRUE(Contains(log, "wrote " + packing)) << log;
}

// `granwave run in.toml --out r.h5 > r.log 2>&1`: the shell already writes r.log, so no
// second writer garbles it; every line of the run is there once.
TEST(RunLog, OutputRedirectedToTheDefaultLogIsNotGarbled) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  std::string command = "cd ";  // appended piecewise: GCC 12's -Wrestrict false positive
  command += shell_quote(dir.root().string());
  command += " && ";
  command += shell_quote(GRANWAVE_BINARY);
  for (const std::string& a : short_run(input, "r.h5")) {
    command += ' ';
    command += shell_quote(a);
  }
  command += " > r.log 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string log = read_text(dir.path("r.log"));
  EXPECT_TRUE(Contains(log, "note: no separate log")) << log;
  const std::size_t wrote = log.find("granwave: wrote r.h5");
  ASSERT_NE(wrote, std::string::npos) << log;
  EXPECT_EQ(log.find("granwave: wrote r.h5", wrote + 1), std::string::npos) << log;
  EXPECT_EQ(log.find('\0'), std::string::npos) << "NUL bytes: two writers overlapped";
}

}  // namespace
}  // namespace granwave::cli_test
