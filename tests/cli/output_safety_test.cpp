// Output safety (issue 15): a refused or failed command never destroys output. Case 1: a
// second command on an output another one is writing is refused before it writes anything
// (the claim PATH.lock, independent of HDF5's file locking). Case 2: no output is one of
// the inputs (through links), and a run file is written under FILE.h5.partial and moved
// into place only when complete, so a killed rerun leaves the old result as it was.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "cli_support.hpp"
#include "granwave/io/output_claim.hpp"

namespace granwave::cli_test {
namespace {

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A granwave started in the background, in `dir`: its pid and, once it ends, its status.
class Background {
 public:
  Background(const TempDir& dir, const std::string& name, const std::vector<std::string>& args)
      : pid_file_(dir.path(name + ".pid")), status_file_(dir.path(name + ".status")) {
    std::string command = "cd " + shell_quote(dir.root().string()) + " && { ";
    command += shell_quote(GRANWAVE_BINARY);
    for (const std::string& a : args) command += " " + shell_quote(a);
    command += " >" + shell_quote(dir.path(name + ".out")) + " 2>&1 </dev/null & echo $! >" +
               shell_quote(pid_file_) + "; wait $!; echo $? >" + shell_quote(status_file_ + ".t") +
               "; mv " + shell_quote(status_file_ + ".t") + " " + shell_quote(status_file_) +
               "; } >/dev/null 2>&1 &";
    EXPECT_EQ(std::system(command.c_str()), 0);
    for (int i = 0; i < 600 && read_text(pid_file_).empty(); ++i) pause();
  }
  ~Background() {
    if (!ended()) ::kill(pid(), SIGKILL);
    wait();
  }
  int pid() const { return std::stoi("0" + read_text(pid_file_)); }
  bool ended() const { return fs::exists(status_file_); }
  // The exit status (128 + signal when killed), or -1 after two minutes.
  int wait() const {
    for (int i = 0; i < 1200 && !ended(); ++i) pause();
    return ended() ? std::stoi(read_text(status_file_)) : -1;
  }
  static void pause() { std::this_thread::sleep_for(std::chrono::milliseconds(100)); }

 private:
  std::string pid_file_, status_file_;
};

// Waits (at most a minute) until `path` exists with at least `bytes` bytes.
bool appears(const std::string& path, std::uintmax_t bytes = 0) {
  for (int i = 0; i < 600; ++i) {
    std::error_code error;
    if (fs::exists(path, error) && fs::file_size(path, error) >= bytes && !error) return true;
    Background::pause();
  }
  return false;
}

// The reference P-wave bar, shortened so that runs take about a second per 1e-3 s.
std::string short_bar(const TempDir& dir) {
  return dir.write("in.toml", with_line(reference_input(), "layers = 200", "layers = 60"));
}

// The argument lists of every subcommand that reads INPUT.toml and writes `out`.
std::vector<std::vector<std::string>> writers_of(const std::string& input, const std::string& out) {
  return {{"run", input, "--out", out},
          {"relax", input, "--out", out},
          {"lattice", input, "--out", out},
          {"eigen", input, "--out", out},
          {"ensemble", input, "--realizations", "1", "--out", out},
          {"modes", input, "--realizations", "1", "--out", out}};
}

void run_against_held_claim(const TempDir& dir, const std::vector<std::string>& args) {
  const std::string out = dir.path("held.h5");
  const OutputClaim held(out);
  ASSERT_EQ(held.state(), OutputClaim::State::held);
  const Outcome o = run_granwave(dir, args);
  EXPECT_EQ(o.status, 2) << args[0] << "\n" << o;
  EXPECT_TRUE(Contains(
      o.err, "output refused: held.h5 is being written by pid " + std::to_string(::getpid())))
      << args[0];
  EXPECT_FALSE(fs::exists(out)) << args[0];
  EXPECT_FALSE(fs::exists(dir.path("held.log"))) << args[0] << ": the log was written";
  EXPECT_FALSE(fs::exists(out + ".partial")) << args[0];
}

// Case 1 as the issue met it: the second run is refused, the first's file is whole. The
// refusal naming the first run's pid proves that the two overlapped; whether the first has
// ended by the time the second returns depends on the machine's speed, so it is not asked.
void second_run_is_refused() {
  const TempDir dir;
  const std::string input = short_bar(dir);
  const Background first(dir, "first",
                         {"run", input, "--out", "w.h5", "--set", "run.duration=1e-2"});
  ASSERT_TRUE(appears(dir.path("w.h5.partial"), 1));
  const Outcome second =
      run_granwave(dir, {"run", input, "--out", "w.h5", "--set", "run.duration=2e-4"});
  EXPECT_EQ(second.status, 2) << second;
  EXPECT_TRUE(Contains(second.err, "w.h5 is being written by pid " + std::to_string(first.pid())));
  ASSERT_EQ(first.wait(), 0) << read_text(dir.path("first.out"));
  const RunFileContents run = read_run_file(dir.path("w.h5"));
  EXPECT_TRUE(run.complete);
  EXPECT_EQ(std::stod(stored_value(run.input_toml, "run", "duration")), 1e-2);
  EXPECT_FALSE(fs::exists(dir.path("w.h5.partial")));
  EXPECT_FALSE(fs::exists(dir.path("w.h5.lock")));
  EXPECT_TRUE(Contains(read_text(dir.path("w.log")), "run.duration=1e-2"))
      << "the second run wrote over the first one's log";
}

TEST(OutputSafety, SecondRunOnTheSameOutIsRefused) { second_run_is_refused(); }

TEST(OutputSafety, SecondRunIsRefusedWithoutHdf5FileLocking) {
  ::setenv("HDF5_USE_FILE_LOCKING", "FALSE", 1);
  second_run_is_refused();
  ::unsetenv("HDF5_USE_FILE_LOCKING");
}

// Case 1 for every subcommand that writes a file, against a claim this test holds.
TEST(OutputSafety, EveryWriterIsRefusedWhileItsOutputIsClaimed) {
  const TempDir dir;
  const std::string input = short_bar(dir);
  for (const auto& args : writers_of(input, "held.h5")) run_against_held_claim(dir, args);
  run_against_held_claim(dir, {"master-equation", "--modes", "3", "--out", "held.h5"});
  const std::string run = dir.write("run.h5", "a run file, not read before the claim");
  run_against_held_claim(dir, {"analyze", run, "--out", "held.h5"});
}

// Case 2: --out naming INPUT.toml, by its name, a symbolic and a hard link.
TEST(OutputSafety, OutEqualToTheInputIsRefused) {
  const TempDir dir;
  const std::string input = short_bar(dir);
  const std::string before = bytes_of(input);
  fs::create_symlink(input, dir.path("link.toml"));
  fs::create_hard_link(input, dir.path("hard.toml"));
  for (const std::string out : {input, std::string("in.toml"), std::string("./in.toml"),
                                dir.path("link.toml"), dir.path("hard.toml")}) {
    for (const auto& args : writers_of("in.toml", out)) {
      const Outcome o = run_granwave(dir, args);
      EXPECT_EQ(o.status, 2) << args[0] << " --out " << out << "\n" << o;
      EXPECT_TRUE(Contains(o.err, "output refused: --out " + out + " is "));
      EXPECT_EQ(bytes_of(input), before) << args[0] << " --out " << out;
    }
  }
  EXPECT_FALSE(fs::exists(dir.path("in.toml.log")));
  const Outcome log = run_granwave(dir, {"run", "in.toml", "--out", "w.h5", "--log", "link.toml"});
  EXPECT_EQ(log.status, 2) << log;
  EXPECT_TRUE(Contains(log.err, "link.toml (written for --out w.h5) is the input in.toml"));
  EXPECT_EQ(bytes_of(input), before);
}

// Case 2: --out naming the packing file the input loads.
TEST(OutputSafety, OutEqualToThePackingIsRefused) {
  const TempDir dir;
  const std::string input = short_bar(dir);
  const std::string packing = dir.write("pk.h5", "stands for a packing file");
  fs::create_symlink(packing, dir.path("link.h5"));
  for (const std::string out : {std::string("pk.h5"), dir.path("link.h5")}) {
    for (auto args : writers_of("in.toml", out)) {
      if (args[0] == "lattice") continue;  // the lattice reads no packing
      for (const char* set : {"packing.type=file", "packing.path=pk.h5"})
        args.insert(args.end(), {"--set", set});
      const Outcome o = run_granwave(dir, args);
      EXPECT_EQ(o.status, 2) << args[0] << " --out " << out << "\n" << o;
      EXPECT_TRUE(Contains(o.err, "is the input pk.h5 (the same file)")) << args[0];
      EXPECT_EQ(read_text(packing), "stands for a packing file") << args[0];
    }
  }
}

// Case 2: a rerun killed while it writes leaves the complete result byte for byte.
TEST(OutputSafety, KilledRerunLeavesTheOldResult) {
  const TempDir dir;
  const std::string input = short_bar(dir);
  const std::vector<std::string> common = {"run",    input,   "--out",
                                           "old.h5", "--set", "output.checkpoint_every=20"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  const Outcome first = run_granwave(dir, with({"--set", "run.duration=2e-4"}));
  ASSERT_EQ(first.status, 0) << first;
  const std::string old = bytes_of(dir.path("old.h5"));
  const std::size_t old_samples = read_run_file(dir.path("old.h5")).time.size();
  // A refused --resume (another input) leaves it too, and no copy to resume later.
  const Outcome refused = run_granwave(dir, with({"--set", "contact.kn=2e5", "--resume"}));
  EXPECT_EQ(refused.status, 2) << refused;
  EXPECT_EQ(bytes_of(dir.path("old.h5")), old);
  EXPECT_FALSE(fs::exists(dir.path("old.h5.partial")));
  for (const bool resume : {false, true}) {
    std::vector<std::string> extra = {"--set", "run.duration=2e-2"};
    if (resume) {
      extra.push_back("--resume");  // of the complete file: it continues a copy
      fs::remove(dir.path("old.h5.partial"));
    }
    const Background rerun(dir, resume ? "resume" : "rerun", with(extra));
    ASSERT_TRUE(appears(dir.path("old.h5.partial"), 1));
    std::this_thread::sleep_for(std::chrono::seconds(1));
    ASSERT_FALSE(rerun.ended()) << read_text(dir.path(resume ? "resume.out" : "rerun.out"));
    ::kill(rerun.pid(), SIGKILL);
    EXPECT_EQ(rerun.wait(), 128 + SIGKILL);
    EXPECT_EQ(bytes_of(dir.path("old.h5")), old) << (resume ? "--resume" : "rerun");
    // What the killed run left is readable under its own name and says it is incomplete.
    EXPECT_FALSE(read_run_file(dir.path("old.h5.partial")).complete);
  }
  // Extending the complete file continues a fresh copy and then moves it into place (a
  // killed run's staged file is continued by --resume too: crash_resume_bitwise_*).
  fs::remove(dir.path("old.h5.partial"));
  const Outcome resumed = run_granwave(dir, with({"--set", "run.duration=4e-4", "--resume"}));
  ASSERT_EQ(resumed.status, 0) << resumed;
  const RunFileContents extended = read_run_file(dir.path("old.h5"));
  EXPECT_TRUE(extended.complete);
  EXPECT_EQ(extended.time.size(), 2 * old_samples - 1);
  EXPECT_FALSE(fs::exists(dir.path("old.h5.partial")));
}

// A finished run leaves its file, its log and its XDMF sidecar, nothing of the staging.
TEST(OutputSafety, FinishedRunLeavesNoStagingFiles) {
  const TempDir dir;
  const std::string input = short_bar(dir);
  const Outcome o = run_granwave(dir, {"run", input, "--out", "w.h5", "--set", "run.duration=1e-4",
                                       "--set", "output.snapshot_every=5"});
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(read_run_file(dir.path("w.h5")).complete);
  const std::string xdmf = read_text(dir.path("w.h5.xdmf"));
  EXPECT_TRUE(Contains(xdmf, ">w.h5:/snapshots/000000/position<"));
  EXPECT_FALSE(Contains(xdmf, "partial"));
  for (const char* left : {"w.h5.partial", "w.h5.partial.xdmf", "w.h5.lock"})
    EXPECT_FALSE(fs::exists(dir.path(left))) << left;
}

}  // namespace
}  // namespace granwave::cli_test
