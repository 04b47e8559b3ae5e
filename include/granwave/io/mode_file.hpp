#pragma once
// Files of `granwave modes` (layout in docs/file-format.md, "Mode files"):
// - one realization file per packing, OUT.h5.parts/realization_NNNNN.h5, written whole or
//   not at all, holding the mode-number spectra of every mode set run from that packing;
// - the mode file OUT.h5: the spectra averaged over the packings (mean of |F|), the scaled
//   amplitudes of eq. 5.4, the frequency-mode images and the fitted transfer rates.
// Spectra have columns kappa - 1 for the bands kappa = 1 .. B (B = L / 2); rows are the
// early samples (every step), the samples (every output.interval) or the frequencies.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "granwave/io/ensemble_file.hpp"

namespace granwave {

// The spectra of one layer field in one run.
struct ModeFieldSpectra {
  std::vector<double> early_amplitude;     // [E, B] A(kappa, t) at every step
  std::vector<double> amplitude;           // [T, B] A(kappa, t) at every output.interval
  std::vector<double> image;               // [F, B] frequency-mode image, F = T/2 + 1
  std::vector<double> inserted_amplitude;  // [T, n] signed amplitude of each inserted mode
  std::vector<double> inserted_frequency;  // [n] its oscillation frequency [Hz]
};

// One mode set run from one packing.
struct ModeSetRun {
  std::vector<int> inserted;             // mode numbers given the standing wave
  std::vector<ModeFieldSpectra> fields;  // in ModeRealizationRecord::fields order
  std::vector<double> clapping;          // [T] contacts opened or closed since t = 0
};

struct ModeRealizationRecord {
  std::string input_toml;  // the realization's full input (its seed included)
  RealizationSummary summary;
  std::vector<std::string> fields;
  int layers = 0, bands = 0;
  double dt = 0.0, interval = 0.0, layer_spacing = 0.0, length = 0.0;
  std::vector<double> early_time, time;  // [E], [T]
  std::vector<ModeSetRun> sets;
};

void write_mode_realization_file(const std::string& path, const ModeRealizationRecord& record);
// Throws std::runtime_error naming the file if it is not a whole mode realization file.
ModeRealizationRecord read_mode_realization_file(const std::string& path);

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// Early-time fits of one mono-chromatic set (thesis 5.2.3): A~(kappa_i) = 1 - b t^2
// (decay), A~(kappa_j) = b_j t^2 (into), b_j = c_i kappa_j; decay_unscaled from
// A(kappa_i, t) / A(kappa_i, 0) = 1 - b t^2 without eq. 5.4.
struct ModeRates {
  double decay = kNoValue, decay_stderr = kNoValue;
  double decay_unscaled = kNoValue, decay_unscaled_stderr = kNoValue;
  double sum_into = kNoValue;  // sum over j != i of b_j, to compare with decay
  double c_i = kNoValue, c_i_stderr = kNoValue;
  std::int64_t samples = 0;               // samples in the fit window
  std::vector<double> into, into_stderr;  // [B]; entry kappa_i - 1 is 0
};

struct ModeFieldAverage {
  std::vector<double> early_amplitude_mean, early_amplitude_stderr;        // [E, B]
  std::vector<double> early_scaled;                                        // [E, B], eq. 5.4
  std::vector<double> amplitude_mean, amplitude_stderr;                    // [T, B]
  std::vector<double> scaled;                                              // [T, B]
  std::vector<double> image_mean, image_stderr;                            // [F, B]
  std::vector<double> inserted_amplitude_mean, inserted_amplitude_stderr;  // [T, n]
  std::vector<double> inserted_frequency_mean, inserted_frequency_stderr;  // [n]
};

struct ModeSetAverage {
  std::vector<int> inserted;
  std::vector<ModeFieldAverage> fields;
  std::vector<double> clapping_mean, clapping_stderr;  // [T]
  bool has_rates = false;                              // mono-chromatic sets only
  ModeRates rates;                                     // on the spectra averaged over the packings
  std::vector<ModeRates> rates_per_realization;
};

// c_i = c_hat kappa_i over the mono-chromatic sets (eq. 5.5).
struct LinearGrowthRecord {
  std::vector<int> inserted;
  std::vector<double> c_i, c_i_stderr;
  double c_hat = kNoValue, c_hat_stderr = kNoValue;
  std::vector<double> c_hat_per_realization, c_hat_stderr_per_realization;  // [R]
};

struct ModeEnsembleRecord {
  std::string granwave_version, input_toml;
  int mpi_ranks = 1, ranks_per_realization = 1;
  std::vector<std::string> fields;
  int layers = 0, bands = 0, early_steps = 0, fit_first = 0, fit_last = 0;
  double dt = 0.0, interval = 0.0, layer_spacing = 0.0, length = 0.0;
  std::vector<double> early_time, time, frequency;  // [E], [T], [F]
  std::vector<double> lattice_frequency;            // [B] P branch of the regular lattice [Hz]
  std::vector<RealizationSummary> realizations;
  std::vector<ModeSetAverage> sets;
  std::vector<std::vector<double>> superposition;  // per field, [F, B]: sum over mono sets
  bool has_linear_growth = false;
  LinearGrowthRecord linear_growth;
};

void write_mode_ensemble_file(const std::string& path, const ModeEnsembleRecord& record);

}  // namespace granwave
