#pragma once
// The log file of a subcommand's work (docs/user-guide.md "Logs and timings"): the command
// line, date, host, ranks and build, the effective input, the time step and how it was
// chosen, stage progress, warnings, the outcome and the timing breakdown. Rank 0 writes
// it; in ensemble and modes each group's rank 0 appends its realizations' lines. Every
// line is flushed at once, so a killed job keeps its log up to the kill.
#include <cstdio>
#include <memory>
#include <string>

#include "granwave/app/cli.hpp"
#include "granwave/config/input.hpp"
#include "granwave/simulation/setup.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

// --log FILE, `none` (or empty) for no log; without --log, `out` with .h5 replaced by .log
// (".log" appended to another name), none when `out` is empty.
std::string log_path(const CommonOptions& o, const std::string& out);

class RunLog {
 public:
  // Collective: rank 0 creates `path` (replacing it; with `append` continuing it after a
  // separator line), and every rank throws the same UsageError if it cannot. No log for
  // an empty path.
  RunLog(const std::string& path, Communicator& communicator, bool append = false);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  bool on() const { return !path_.empty(); }
  const std::string& path() const { return path_; }
  // Appends `text` and a newline if it has none. On a rank other than 0 the file is
  // opened for appending first (the rank 0 of a group of ranks).
  void write(const std::string& text);

  // The head: command line, date (UTC), host, ranks, build, the effective input.
  void write_header(const Invocation& in, const std::string& effective_toml);

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  bool silent_ = false;  // rank 0: the log would be the file stdout or stderr writes to
};

// A message for the user (the time step, a warning): on stdout with the summary, on
// stderr with --json (stdout holds the JSON object), nowhere with --quiet; and in the log.
void announce(const CommonOptions& o, RunLog& log, int rank, const std::string& text);

// "dt = 2e-07 s (run.dt; t_c/dt = 47.1), 100 steps, 5 per sample" and the like.
std::string time_step_text(const Input& input, const TimeStepChoice& ts);

// Lines of a stage at most every `out_seconds` on `out` (may be null) and every
// `log_seconds` in the log (if on), on rank 0 only; the last line of a stage always.
class StageProgress {
 public:
  StageProgress(std::FILE* out, RunLog* log, double out_seconds = 5.0, double log_seconds = 10.0);
  void report(double wall_seconds, const std::string& text, bool last = false);

 private:
  std::FILE* out_;
  RunLog* log_;
  double out_every_, log_every_;
  double out_last_ = 0.0, log_last_ = 0.0;
};

// The relaxation's progress reporter for Simulation::set_relax_progress: "relax: step S,
// t = T of at most M s, E_kin/E_pot = R (target X), elapsed E" on stderr (not with
// --quiet) and in the log, from rank 0; the outcome at the end in the log only.
Simulation::RelaxProgressFn relax_progress(const CommonOptions& o, RunLog& log, int rank);

// "relax (damped): converged after 1200 steps (2.4e-4 s simulated) in 1.2 s, ..."
std::string relax_outcome_text(const RelaxRecord& r);

}  // namespace granwave
