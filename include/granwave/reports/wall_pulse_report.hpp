#pragma once
// `granwave analyze` of a wall sound test (source.type = "wall_cosine"): the source wall's
// and the opposite (receiver) wall's stress signals turned into speeds, damping ratio and
// spectra (analysis/wall_pulse.hpp), as a summary, JSON and /analysis/wall_pulse.
#include <string>

#include "granwave/analysis/wall_pulse.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/reports/json_output.hpp"

namespace granwave {

struct WallPulseReport {
  std::string source_wall, receiver_wall;
  WallPulse pulse;
};

// Throws InputError naming `origin` when the run lacks either wall's signals.
WallPulseReport wall_pulse_report(const RunFileContents& run, const std::string& source_wall,
                                  const std::string& origin);
std::string wall_pulse_summary(const WallPulseReport& report);
JsonObject wall_pulse_json(const WallPulseReport& report, const std::string& analysis_file);
// The analysis file with /analysis/wall_pulse (written whole, replacing an older one).
void write_wall_pulse_file(const std::string& path, const std::string& granwave_version,
                           const std::string& run_file, const std::string& run_input,
                           const WallPulseReport& report);

}  // namespace granwave
