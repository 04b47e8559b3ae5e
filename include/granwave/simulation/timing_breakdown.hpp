#pragma once
// The timing breakdown of a run's step loop over the ranks (docs/user-guide.md "Logs and
// timings"; stored as /perf/timing, docs/file-format.md).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "granwave/domain/communicator.hpp"
#include "granwave/integrate/phase_timer.hpp"
#include "granwave/io/run_file.hpp"

namespace granwave {

// Rows force, neighbor, communication, output, other (= total minus the four), total and,
// given `relax_seconds`, relax: min, avg and max over the ranks of each rank's seconds.
// Collective (every rank calls it, with relax_seconds given on all or none); complete on
// rank 0, empty elsewhere.
std::vector<PhaseTiming> timing_breakdown(Communicator& communicator,
                                          const std::array<double, kLoopPhaseCount>& phases,
                                          double total_seconds,
                                          std::optional<double> relax_seconds);

// The rows as a table in the manner of LAMMPS's "MPI task timing breakdown".
std::string timing_table(const std::vector<PhaseTiming>& rows, int ranks);

}  // namespace granwave
