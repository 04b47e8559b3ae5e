#include "granwave/workflows/realizations.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <stdexcept>

namespace granwave {

std::string realization_path(const std::string& out, int index) {
  char name[64];
  std::snprintf(name, sizeof name, "realization_%05d.h5", index);
  return (std::filesystem::path(out + ".parts") / name).string();
}

std::vector<std::string> seeded_overrides(const std::vector<std::string>& overrides,
                                          const Input& base, int index) {
  std::vector<std::string> seeded = overrides;
  seeded.push_back("packing.polydispersity.seed=" +
                   std::to_string(base.packing.polydispersity.seed + index));
  return seeded;
}

RealizationOutcome run_realizations(const RealizationWork& work, Communicator& world) {
  const int g = work.ranks_per_realization;
  if (g < 1 || world.size() % g != 0)
    throw std::invalid_argument("--ranks-per-realization " + std::to_string(g) +
                                " does not divide the " + std::to_string(world.size()) +
                                " ranks of the job");
  if (work.count < 1) throw std::invalid_argument("--realizations must be >= 1");
  const int groups = world.size() / g, color = world.rank() / g;
  std::unique_ptr<Communicator> group = world.split(color);
  if (group->rank() == 0) {
    std::error_code error;  // several groups may create it at once
    std::filesystem::create_directories(work.out + ".parts", error);
  }
  RealizationOutcome outcome;
  for (int r = color; r < work.count; r += groups) {
    const std::string path = realization_path(work.out, r);
    // Done (a resumed job) as the group's rank 0 sees it: the group then runs it or not
    // as one.
    if (decided_by_root(*group, std::filesystem::exists(path))) {
      work.check_done(r, path);
      ++outcome.skipped;
      continue;
    }
    work.run(r, path, *group);
    ++outcome.ran;
  }
  std::int64_t barrier = 0;  // every realization file is written before anyone reads them
  world.sum_all(std::span<std::int64_t>(&barrier, 1));
  return outcome;
}

}  // namespace granwave
