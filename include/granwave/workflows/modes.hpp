#pragma once
// The standing-wave protocol of thesis 5.2 (physics.md 11) as one job, `granwave modes`:
// for each packing (realization r: packing.polydispersity.seed + r, relaxed once and
// saved as OUT.h5.parts/packing_NNNNN.h5) every mode set of [modes] sets is inserted as a
// standing wave (source standing_wave) and followed in time; the mode-number spectra of
// the [modes] fields are kept at every step for the first modes.early_steps steps and at
// every output.interval to run.duration. Realizations are grouped and resumed by
// run_realizations (granwave/workflows/realizations.hpp), so the result does not depend on the
// grouping and a killed job resumes; rank 0 then averages |F| over the packings and fits
// the transfer rates into OUT.h5 (granwave/io/mode_file.hpp).
#include <functional>
#include <string>
#include <vector>

#include "granwave/config/input.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/io/mode_file.hpp"
#include "granwave/workflows/realizations.hpp"

namespace granwave {

struct ModesOptions {
  std::string input_file;
  std::vector<std::string> overrides;  // --set key=value, as for `run`
  int realizations = 1;
  int ranks_per_realization = 1;
  std::string out;
  // Called on each group's rank 0 after a realization file is written (tests stop here).
  std::function<void(int index)> after_realization;
  // Gets each realization's progress line too (RealizationWork::report). May be empty.
  std::function<void(const std::string& line)> report;
};

// c_hat estimated another way than the protocol's fit: read at one early sample (the
// thesis reads b^i_j = A~(kappa_j, t)/t^2 at t = 10 steps, caption of its Fig. 5.14) or
// fitted over another window of early samples; on the averaged spectra and per packing.
inline constexpr std::size_t kThesisReadingStep = 10;
struct CHatEstimate {
  bool reading = true;                     // a reading at sample `first`, else a fit first..last
  std::size_t first = 0, last = 0;         // early-sample indices (every step: t = index dt)
  double c_hat = 0.0, c_hat_stderr = 0.0;  // s^-2, averaged spectra (stderr of the c_i fit)
  double per_packing_mean = 0.0, per_packing_std = 0.0;  // s^-2 over the packings
};
struct ModesOutcome {
  RealizationOutcome realizations;
  ModeEnsembleRecord record;                  // what OUT.h5 holds; on rank 0 only
  std::vector<CHatEstimate> c_hat_estimates;  // on rank 0 only; not stored in OUT.h5
};

// Collective over `world`. Throws InputError for an input the protocol cannot run (no
// standing_wave source, more than one realization without polydispersity, an unknown
// field, early samples beyond the run) or realization files made from another input.
ModesOutcome run_modes(const ModesOptions& options, Communicator& world);

// The mode sets of an input: [modes] sets, or the one set source.modes.
std::vector<std::vector<int>> mode_sets(const Input& input);

// Averages over the realizations (mean of each packing's |F|), eq. 5.4 on the averages,
// the superposed images and the lattice's P frequencies, without the rate fits.
ModeEnsembleRecord average_mode_realizations(const std::vector<ModeRealizationRecord>& all,
                                             const Input& base);

// The early-time fits of thesis 5.2.3 for every mono-chromatic set, on the averaged
// spectra and per realization, and the linear growth c_i = c_hat kappa_i over them.
void fit_mode_rates(ModeEnsembleRecord& record, const std::vector<ModeRealizationRecord>& all);

// The thesis's reading first (the headline), then readings at 5, 20, 50 steps and fits
// over 1..10, 1..20, 5..50 and the protocol's window, each where the early samples reach.
// Empty without linear growth (fewer than 2 mono-chromatic sets).
std::vector<CHatEstimate> c_hat_estimates(const ModeEnsembleRecord& record,
                                          const std::vector<ModeRealizationRecord>& all);
// "reading at step 10", "fit over steps 1..50".
std::string c_hat_estimate_label(const CHatEstimate& estimate);

// P-branch frequency of the input's regular lattice along z at k = 2 pi kappa / length,
// kappa = 1 .. bands [Hz] (with the contact preload); NaN where the lattice model does
// not describe the input.
std::vector<double> lattice_mode_frequencies(const Input& input, int bands, double length);

}  // namespace granwave
