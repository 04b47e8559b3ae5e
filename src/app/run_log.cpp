#include "granwave/app/run_log.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "granwave/core/message_text.hpp"

namespace granwave {

std::string log_path(const CommonOptions& o, const std::string& out) {
  if (o.log_given) return o.log == "none" ? std::string() : o.log;
  if (out.empty()) return {};
  const std::string h5 = ".h5";
  if (out.size() > h5.size() && out.compare(out.size() - h5.size(), h5.size(), h5) == 0)
    return out.substr(0, out.size() - h5.size()) + ".log";
  return out + ".log";
}

namespace {

// Whether `path` is the file this process's stdout or stderr already writes to.
bool is_standard_stream(const std::string& path) {
  struct stat file {};
  if (::stat(path.c_str(), &file) != 0) return false;
  for (int fd : {STDOUT_FILENO, STDERR_FILENO}) {
    struct stat stream {};
    if (::fstat(fd, &stream) == 0 && stream.st_dev == file.st_dev && stream.st_ino == file.st_ino)
      return true;
  }
  return false;
}

// " (target X)" when relax.force_residual is a criterion, else nothing.
std::string residual_target_text(double target) {
  if (target <= 0.0) return "";
  char text[48];
  std::snprintf(text, sizeof text, " (target %.3g)", target);
  return text;
}
}  // namespace

RunLog::RunLog(const std::string& path, Communicator& communicator, bool append) {
  if (path.empty()) return;
  path_ = path;
  std::string failure;
  if (communicator.rank() == 0) {
    std::error_code ignored;  // a missing folder shows as the open's failure
    const auto parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent, ignored);
    if (is_standard_stream(path)) {
      // `granwave run in.toml > out.log` with the default log out.log: the shell's stream
      // already fills that file, and a second writer from offset 0 would garble both.
      std::fprintf(stderr, "granwave: note: no separate log, %s is where the output goes\n",
                   path.c_str());
      silent_ = true;
    } else {
      file_ = std::fopen(path.c_str(), append ? "a" : "w");
      if (file_ == nullptr) failure = std::strerror(errno);
    }
  }
  // Decided by rank 0's outcome, so that every rank stops here alike.
  if (!decided_by_root(communicator, file_ != nullptr || silent_))
    throw UsageError{"--log: cannot write the log '" + path + "'" +
                     (failure.empty() ? "" : ": " + failure)};
  if (append && file_ != nullptr)
    write("\n==================== continued (--resume) ====================\n");
}

RunLog::~RunLog() {
  if (file_ != nullptr) std::fclose(file_);
}

void RunLog::write(const std::string& text) {
  if (path_.empty() || silent_) return;
  if (file_ == nullptr) file_ = std::fopen(path_.c_str(), "a");
  if (file_ == nullptr) return;  // a group's rank 0 that cannot append: its lines are on stdout
  std::string line = text;
  if (line.empty() || line.back() != '\n') line += '\n';
  // One write per line, so that the lines of several groups do not mix.
  std::fwrite(line.data(), 1, line.size(), file_);
  std::fflush(file_);
}

void RunLog::write_header(const Invocation& in, const std::string& effective_toml) {
  if (file_ == nullptr) return;
  char date[64] = "?";
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  if (gmtime_r(&now, &utc) != nullptr) std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
  char host[256] = "?";
  if (gethostname(host, sizeof host) != 0) std::strcpy(host, "?");
  host[sizeof host - 1] = '\0';
  std::string head = "command: " + in.command_line + "\n";
  head += std::string("date: ") + date + "\nhost: " + host + "\n";
  head += "ranks: " + std::to_string(in.communicator.size()) + "\n";
  head += version_text();
  head += "effective input (after --set):\n" + effective_toml;
  if (!effective_toml.empty() && effective_toml.back() != '\n') head += '\n';
  head += "end of effective input\n";
  write(head);
}

void announce(const CommonOptions& o, RunLog& log, int rank, const std::string& text) {
  if (rank != 0) return;
  log.write(text);
  if (o.verbosity == Verbosity::quiet) return;
  std::FILE* out = o.json ? stderr : stdout;
  std::fprintf(out, "granwave: %s\n", text.c_str());
  std::fflush(out);
}

std::string time_step_text(const Input& input, const TimeStepChoice& ts) {
  char text[320];
  const double tc = ts.contact_duration;
  const std::string steps = count_text(ts.steps, "step") + ", " +
                            std::to_string(ts.steps_per_sample) + " per sample of " +
                            "output.interval";
  if (input.run.dt) {
    std::snprintf(text, sizeof text, "dt = %.6g s (from run.dt; t_c = %.4g s, t_c/dt = %.3g), %s",
                  ts.dt, tc, tc / ts.dt, steps.c_str());
  } else {
    std::snprintf(text, sizeof text,
                  "dt = %.6g s (automatic: output.interval / %ld, the largest such step "
                  "<= t_c/50; t_c = %.4g s), %s",
                  ts.dt, ts.steps_per_sample, tc, steps.c_str());
  }
  return text;
}

StageProgress::StageProgress(std::FILE* out, RunLog* log, double out_seconds, double log_seconds)
    : out_(out), log_(log), out_every_(out_seconds), log_every_(log_seconds) {}

void StageProgress::report(double wall, const std::string& text, bool last) {
  if (out_ != nullptr && (last || wall - out_last_ >= out_every_)) {
    std::fprintf(out_, "granwave: %s\n", text.c_str());
    std::fflush(out_);
    out_last_ = wall;
  }
  if (log_ != nullptr && (last || wall - log_last_ >= log_every_)) {
    log_->write(text);
    log_last_ = wall;
  }
}

Simulation::RelaxProgressFn relax_progress(const CommonOptions& o, RunLog& log, int rank) {
  if (rank != 0) return {};
  auto lines = std::make_shared<StageProgress>(o.verbosity == Verbosity::quiet ? nullptr : stderr,
                                               log.on() ? &log : nullptr);
  RunLog* sink = log.on() ? &log : nullptr;
  return [lines, sink](const Simulation::RelaxProgress& p) {
    if (p.outcome != nullptr) {  // the summary says it on the terminal
      if (sink != nullptr) sink->write(relax_outcome_text(*p.outcome));
      return;
    }
    char text[320];
    std::snprintf(text, sizeof text,
                  "relax: step %ld, t = %.4g s of at most %.4g s, E_kin/E_pot = %.3g "
                  "(target %.3g), force residual %.3g%s, elapsed %s",
                  p.step, p.time, p.max_time, p.ratio, p.target, p.residual,
                  residual_target_text(p.residual_target).c_str(),
                  duration_text(p.wall_seconds).c_str());
    lines->report(p.wall_seconds, text);
  };
}

std::string relax_outcome_text(const RelaxRecord& r) {
  char text[400];
  std::snprintf(text, sizeof text,
                "relax (%s): %s after %s (%.6g s simulated) in %s, E_kin/E_pot = %.3g, "
                "force residual %.3g%s, coordination number %.6f",
                r.method.c_str(), r.converged ? "converged" : "NOT converged",
                count_text(r.steps, "step").c_str(), r.time, duration_text(r.wall_seconds).c_str(),
                r.ratio, r.force_residual, residual_target_text(r.force_residual_target).c_str(),
                r.coordination_number);
  return text;
}

}  // namespace granwave
