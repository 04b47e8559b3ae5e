#pragma once
// A run stopped by its self-monitor (simulation/run_monitor.hpp) keeps its file readable
// with complete = 0 and says why in the root attribute `stopped` (docs/file-format.md).
#include <optional>
#include <string>

#include "granwave/io/run_file.hpp"

namespace granwave {

void write_stop_reason(RunFileWriter& writer, const std::string& reason);
// The reason of a stopped run file, none for any other (or no) run file.
std::optional<std::string> read_stop_reason(const std::string& path);

}  // namespace granwave
