#pragma once
#include <string>
// A progress line with ETA, for rank 0 of long runs (on stderr and in the log).
#include <cstdio>

namespace granwave {

class RunLog;

class ProgressLine {
 public:
  // `out` (may be null: no line) gets a line at most every min_interval seconds, the log
  // (may be null) at most every log_interval seconds; both get the last step.
  explicit ProgressLine(std::FILE* out, RunLog* log = nullptr, double min_interval_seconds = 2.0,
                        double log_interval_seconds = 10.0);
  bool any() const { return out_ != nullptr || log_ != nullptr; }
  // `state` (may be empty) ends the line: what the run is converging to (walls' stresses).
  void update(long step, long steps, double wall_seconds, long particles,
              const std::string& state = "");
  void finish();

 private:
  std::FILE* out_;
  RunLog* log_;
  double min_interval_, log_interval_;
  double last_print_ = -1e30, last_log_ = -1e30;
  bool tty_;
  bool printed_ = false;
};

// The workflows print one line per finished realization on stdout. With --json (stdout
// carries one JSON object) those lines go to stderr, with --quiet nowhere, for as long
// as this lives.
class StdoutDiversion {
 public:
  enum class To { nowhere_else, stderr_stream, null_device };
  explicit StdoutDiversion(To to);
  ~StdoutDiversion();
  StdoutDiversion(const StdoutDiversion&) = delete;
  StdoutDiversion& operator=(const StdoutDiversion&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace granwave
