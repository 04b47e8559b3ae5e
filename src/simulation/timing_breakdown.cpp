#include "granwave/simulation/timing_breakdown.hpp"

#include <algorithm>
#include <cstdio>

namespace granwave {

std::vector<PhaseTiming> timing_breakdown(Communicator& communicator,
                                          const std::array<double, kLoopPhaseCount>& phases,
                                          double total_seconds,
                                          std::optional<double> relax_seconds) {
  std::vector<std::string> names(kLoopPhaseNames.begin(), kLoopPhaseNames.end());
  std::vector<double> mine(phases.begin(), phases.end());
  double charged = 0.0;
  for (double s : phases) charged += s;
  names.insert(names.end(), {"other", "total"});
  mine.insert(mine.end(), {std::max(0.0, total_seconds - charged), total_seconds});
  if (relax_seconds) {
    names.push_back("relax");
    mine.push_back(*relax_seconds);
  }
  // The same number of values from every rank, so one gather serves.
  const std::vector<double> all = communicator.gather_to_root(mine);
  if (communicator.rank() != 0) return {};
  const std::size_t n = mine.size(), ranks = all.size() / n;
  std::vector<PhaseTiming> rows(n);
  for (std::size_t k = 0; k < n; ++k) {
    PhaseTiming& row = rows[k];
    row.phase = names[k];
    row.min_seconds = row.max_seconds = all[k];
    double sum = 0.0;
    for (std::size_t q = 0; q < ranks; ++q) {
      const double s = all[q * n + k];
      row.min_seconds = std::min(row.min_seconds, s);
      row.max_seconds = std::max(row.max_seconds, s);
      sum += s;
    }
    row.avg_seconds = sum / double(ranks);
  }
  const double total = rows[kLoopPhaseCount + 1].avg_seconds;
  for (PhaseTiming& row : rows) row.percent = total > 0.0 ? 100.0 * row.avg_seconds / total : 0.0;
  return rows;
}

std::string timing_table(const std::vector<PhaseTiming>& rows, int ranks) {
  char line[160];
  std::snprintf(line, sizeof line, "timing of the step loop, wall seconds over %d %s:\n", ranks,
                ranks == 1 ? "rank" : "ranks");
  std::string text = line;
  std::snprintf(line, sizeof line, "  %-14s %11s %11s %11s %7s\n", "phase", "min [s]", "avg [s]",
                "max [s]", "%total");
  text += line;
  for (const PhaseTiming& r : rows) {
    // The relaxation came before the loop: its share of the loop's time is no share.
    if (r.phase == "relax") {
      std::snprintf(line, sizeof line, "  %-14s %11.4g %11.4g %11.4g  (before the loop)\n",
                    r.phase.c_str(), r.min_seconds, r.avg_seconds, r.max_seconds);
    } else {
      std::snprintf(line, sizeof line, "  %-14s %11.4g %11.4g %11.4g %7.1f\n", r.phase.c_str(),
                    r.min_seconds, r.avg_seconds, r.max_seconds, r.percent);
    }
    text += line;
  }
  return text;
}

}  // namespace granwave
