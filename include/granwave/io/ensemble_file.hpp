#pragma once
// Files of `granwave ensemble` (layout in docs/file-format.md):
// - one realization file per seed, OUT.h5.parts/realization_NNNNN.h5, written whole or
//   not at all; an ensemble that was killed resumes by skipping the ones that exist;
// - the ensemble file OUT.h5: per-realization summaries and the averages over them.
// Signals are time-major [T, L]; spectra frequency-major [F, L] (F = T/2 + 1) with
// columns layers (frequency-space diagram) or wavenumbers (dispersion image).
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "granwave/io/packing_file.hpp"

namespace granwave {

struct RealizationSummary {
  std::int64_t index = 0;
  std::int64_t seed = 0;
  RelaxRecord relax;
  double speed = std::numeric_limits<double>::quiet_NaN();  // first-lobe speed [m/s]
  double clapping = 0.0;  // contacts opened or closed from excitation to the end
};

struct RealizationRecord {
  std::string input_toml;  // the realization's full input (its seed included)
  std::string field;       // the layer signal analysed, e.g. "v_z"
  RealizationSummary summary;
  int samples = 0, layers = 0;
  double interval = 0.0, layer_spacing = 0.0;
  std::vector<double> time, layer_z;  // [T], [L]
  std::vector<double> signal;         // [T, L]
  std::vector<double> clapping;       // [T]
  std::vector<double> spectrum;       // [F, L]   |F(f, z)|
  std::vector<double> dispersion;     // [F, L]   |F(f, k)|
};

void write_realization_file(const std::string& path, const RealizationRecord& record);
// Throws std::runtime_error naming the file if it is not a whole realization file.
RealizationRecord read_realization_file(const std::string& path);

struct EnsembleRecord {
  std::string granwave_version, input_toml, field;
  int mpi_ranks = 1, ranks_per_realization = 1;
  int samples = 0, layers = 0;
  std::vector<RealizationSummary> realizations;
  std::vector<double> time, layer_z, frequency, wavenumber;
  // Mean and standard error of the mean over the realizations (0 for one realization).
  std::vector<double> signal_mean, signal_stderr;          // [T, L]
  std::vector<double> clapping_mean, clapping_stderr;      // [T]
  std::vector<double> spectrum_mean, spectrum_stderr;      // [F, L]
  std::vector<double> dispersion_mean, dispersion_stderr;  // [F, L]
};

void write_ensemble_file(const std::string& path, const EnsembleRecord& record);

}  // namespace granwave
