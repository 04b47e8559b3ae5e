#include "granwave/app/progress.hpp"

#include <fcntl.h>
#include <unistd.h>

namespace granwave {

ProgressLine::ProgressLine(std::FILE* out, double min_interval_seconds)
    : out_(out), min_interval_(min_interval_seconds), tty_(isatty(fileno(out)) != 0) {}

void ProgressLine::update(long step, long steps, double wall, long particles) {
  const bool last = step >= steps;
  if (!last && wall - last_print_ < min_interval_) return;
  last_print_ = wall;
  const double fraction = steps > 0 ? double(step) / double(steps) : 1.0;
  const double eta = fraction > 0.0 ? wall * (1.0 - fraction) / fraction : 0.0;
  const double rate = wall > 0.0 ? double(step) * double(particles) / wall : 0.0;
  // On a terminal the line is redrawn in place; in a job log each update is a line.
  std::fprintf(out_,
               "%sstep %ld/%ld (%5.1f%%)  elapsed %.1f s  ETA %.1f s  %.3g particle-steps/s%s",
               tty_ ? "\r" : "", step, steps, 100.0 * fraction, wall, eta, rate, tty_ ? "" : "\n");
  std::fflush(out_);
  printed_ = true;
}

void ProgressLine::finish() {
  if (tty_ && printed_) std::fputc('\n', out_);
}

StdoutDiversion::StdoutDiversion(To to) {
  if (to == To::nowhere_else) return;
  const int target = to == To::stderr_stream ? STDERR_FILENO : open("/dev/null", O_WRONLY);
  if (target < 0) return;
  std::fflush(stdout);
  saved_ = dup(STDOUT_FILENO);
  if (saved_ >= 0) dup2(target, STDOUT_FILENO);
  if (target != STDERR_FILENO) close(target);
}

StdoutDiversion::~StdoutDiversion() {
  if (saved_ < 0) return;
  std::fflush(stdout);
  dup2(saved_, STDOUT_FILENO);
  close(saved_);
}

}  // namespace granwave
