#pragma once
// A progress line with ETA, for rank 0 of long runs.
#include <cstdio>

namespace granwave {

class ProgressLine {
 public:
  explicit ProgressLine(std::FILE* out, double min_interval_seconds = 2.0);
  // Prints at most every min_interval seconds (and at the end).
  void update(long step, long steps, double wall_seconds, long particles);
  void finish();

 private:
  std::FILE* out_;
  double min_interval_;
  double last_print_ = -1e30;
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
