#include "granwave/app/progress.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <string>

#include "granwave/app/run_log.hpp"
#include "granwave/core/message_text.hpp"

namespace granwave {

ProgressLine::ProgressLine(std::FILE* out, RunLog* log, double min_interval_seconds,
                           double log_interval_seconds)
    : out_(out),
      log_(log),
      min_interval_(min_interval_seconds),
      log_interval_(log_interval_seconds),
      tty_(out != nullptr && isatty(fileno(out)) != 0) {}

void ProgressLine::update(long step, long steps, double wall, long particles,
                          const std::string& state) {
  const bool last = step >= steps;
  const bool print = out_ != nullptr && (last || wall - last_print_ >= min_interval_);
  const bool log = log_ != nullptr && (last || wall - last_log_ >= log_interval_);
  if (!print && !log) return;
  const double fraction = steps > 0 ? double(step) / double(steps) : 1.0;
  const double eta = fraction > 0.0 ? wall * (1.0 - fraction) / fraction : 0.0;
  const double rate = wall > 0.0 ? double(step) * double(particles) / wall : 0.0;
  char text[512];
  std::snprintf(text, sizeof text,
                "step %ld/%ld (%5.1f%%)  elapsed %.1f s  ETA %s  %.3g particle-steps/s%s%s", step,
                steps, 100.0 * fraction, wall, duration_text(eta).c_str(), rate,
                state.empty() ? "" : "  ", state.c_str());
  if (log) {
    log_->write(std::string("run: ") + text);
    last_log_ = wall;
  }
  if (!print) return;
  last_print_ = wall;
  // On a terminal the line is redrawn in place; in a job log each update is a line.
  std::fprintf(out_, "%s%s%s", tty_ ? "\r" : "", text, tty_ ? "" : "\n");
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
