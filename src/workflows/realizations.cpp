#include "granwave/workflows/realizations.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <sstream>
#include <stdexcept>

#include "granwave/core/message_text.hpp"

namespace granwave {

std::string realization_path(const std::string& out, int index) {
  char name[64];
  std::snprintf(name, sizeof name, "realization_%05d.h5", index);
  return (std::filesystem::path(out + ".parts") / name).string();
}

std::vector<std::string> seeded_overrides(const std::vector<std::string>& overrides,
                                          const Input& base, int index) {
  std::vector<std::string> seeded = overrides;
  const std::string seed = std::to_string(base.packing.polydispersity.seed + index);
  seeded.push_back(override_with_origin("packing.polydispersity.seed=" + seed,
                                        "the seed of realization " + std::to_string(index) +
                                            ", the input's seed + " + std::to_string(index)));
  return seeded;
}

namespace {

// "line N: 'text' here, 'text' in the file", for the first line where two inputs differ.
std::string first_difference(const std::string& expected, const std::string& stored) {
  std::istringstream a(expected), b(stored);
  std::string line_a, line_b;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, line_a));
    const bool more_b = static_cast<bool>(std::getline(b, line_b));
    if (!more_a && !more_b) return "";
    if (!more_a) line_a = "(end)";
    if (!more_b) line_b = "(end)";
    if (line_a != line_b)
      return "line " + std::to_string(line) + " of the stored input is '" + line_b +
             "' where this job's input has '" + line_a + "'";
  }
}

}  // namespace

FileError foreign_realization_error(const std::string& part, const std::string& out,
                                    const std::string& stored_toml,
                                    const std::string& expected_toml) {
  const std::string difference = first_difference(expected_toml, stored_toml);
  return FileError(part, "",
                   "was made by a job with another input or setting" +
                       (difference.empty() ? std::string() : " (" + difference + ")") +
                       "; remove " + out + ".parts to start afresh, or run the job as it was");
}

void create_parent_directories(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
}

RealizationOutcome run_realizations(const RealizationWork& work, Communicator& world) {
  const int g = work.ranks_per_realization;
  if (g < 1 || world.size() % g != 0)
    throw std::invalid_argument("--ranks-per-realization " + std::to_string(g) +
                                " does not divide the job's " + count_text(world.size(), "rank"));
  if (work.count < 1) throw std::invalid_argument("--realizations must be >= 1");
  const int groups = world.size() / g, color = world.rank() / g;
  std::unique_ptr<Communicator> group = world.split(color);
  if (group->rank() == 0) {
    std::error_code error;  // several groups may create it at once
    std::filesystem::create_directories(work.out + ".parts", error);
  }
  RealizationOutcome outcome;
  const int share = (work.count - color + groups - 1) / groups;  // this group's realizations
  const auto group_start = std::chrono::steady_clock::now();
  double running = 0.0;  // seconds spent running realizations (not skipping them)
  for (int r = color; r < work.count; r += groups) {
    const std::string path = realization_path(work.out, r);
    // Done (a resumed job) as the group's rank 0 sees it: the group then runs it or not
    // as one.
    if (decided_by_root(*group, std::filesystem::exists(path))) {
      work.check_done(r, path);
      ++outcome.skipped;
      continue;
    }
    const auto start = std::chrono::steady_clock::now();
    const RealizationDone done = work.run(r, path, *group);
    ++outcome.ran;
    if (group->rank() != 0) continue;
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - start).count();
    running += wall;
    const int finished = outcome.ran + outcome.skipped;
    const double eta = running / outcome.ran * (share - finished);
    char line[512];
    std::snprintf(line, sizeof line,
                  "granwave: realization %d of %d (seed %lld) done in %s: C = %.4f, %s; %d of %d "
                  "here, elapsed %s, ETA %s",
                  r + 1, work.count, static_cast<long long>(done.summary.seed),
                  duration_text(wall).c_str(), done.summary.relax.coordination_number,
                  done.detail.c_str(), finished, share,
                  duration_text(std::chrono::duration<double>(now - group_start).count()).c_str(),
                  duration_text(eta).c_str());
    std::printf("%s\n", line);
    std::fflush(stdout);
    if (work.report) work.report(line);
    if (work.after_realization) work.after_realization(r);
  }
  std::int64_t barrier = 0;  // every realization file is written before anyone reads them
  world.sum_all(std::span<std::int64_t>(&barrier, 1));
  return outcome;
}

}  // namespace granwave
