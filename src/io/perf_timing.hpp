#pragma once
// /perf/timing of a run file: the timing breakdown of the step loop, one row per phase;
// and /perf/communication: what the ranks exchanged in it.
#include <hdf5.h>

#include <vector>

#include "granwave/io/run_file.hpp"

namespace granwave {

// Writes (replacing) the group `timing` under `perf`.
void write_perf_timing(hid_t perf, const std::vector<PhaseTiming>& rows);
std::vector<PhaseTiming> read_perf_timing(hid_t perf);
// Writes (replacing) the group `communication` under `perf`.
void write_perf_communication(hid_t perf, const CommunicationRecord& record);
CommunicationRecord read_perf_communication(hid_t perf);

}  // namespace granwave
