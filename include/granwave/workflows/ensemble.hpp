#pragma once
// Ensembles of weakly polydisperse wave runs (physics.md 5; thesis 5.1): the job's ranks
// split into groups of g, each group runs its share of the seeds (relax, excite, record,
// Fourier magnitudes) and writes one realization file per seed; then rank 0 averages
// |F| over the realizations (mean and standard error) into the ensemble file.
// Realization r uses packing.polydispersity.seed + r; the grouping and resuming are those
// of run_realizations (granwave/workflows/realizations.hpp), so the results do not depend on g
// and a killed ensemble resumes where it stopped and ends with the same file.
#include <functional>
#include <string>
#include <vector>

#include "granwave/domain/communicator.hpp"
#include "granwave/io/ensemble_file.hpp"
#include "granwave/workflows/realizations.hpp"

namespace granwave {

struct EnsembleOptions {
  std::string input_file;
  std::vector<std::string> overrides;  // --set key=value, as for `run`
  int realizations = 1;
  int ranks_per_realization = 1;
  std::string out;            // the ensemble file; realization files go to out + ".parts/"
  std::string field = "v_z";  // the layer signal to transform (any of layer_field_names())
  // Called on each group's rank 0 after a realization file is written (tests stop here).
  std::function<void(int index)> after_realization;
  // Gets each realization's progress line too (RealizationWork::report). May be empty.
  std::function<void(const std::string& line)> report;
};

using EnsembleOutcome = RealizationOutcome;

// Collective over `world`. Throws InputError for a bad input or realization files made
// from another input, std::invalid_argument if world.size() is not a multiple of g.
EnsembleOutcome run_ensemble(const EnsembleOptions& options, Communicator& world);

// The averages over the realizations, in the given order.
EnsembleRecord average_realizations(const std::vector<RealizationRecord>& realizations);

}  // namespace granwave
