#pragma once
// What `granwave run --resume` needs of a run file besides its checkpoint, read without
// loading anything that grows with the particle count (read_run_file loads /packing whole).
#include <cstdint>
#include <string>

namespace granwave {

struct RunFileSummary {
  std::string input_toml;
  std::int64_t signal_rows = 0;  // rows of /signals/time (0 if there is none)
  std::int64_t snapshots = 0;    // groups under /snapshots
  bool has_packing_ids = false;  // whether /packing/id exists
};

// Throws FileError naming the file if it is not a run file of this writer.
RunFileSummary read_run_file_summary(const std::string& path);

}  // namespace granwave
