#pragma once
// `granwave analyze`: the analysis products of physics.md section 8 for one run file,
// computed with the pure functions of the analysis layer (docs/analysis.md).
#include <array>
#include <string>
#include <vector>

#include "granwave/analysis/dispersion.hpp"
#include "granwave/analysis/spectral_ratio.hpp"
#include "granwave/analysis/stiffness_tensor.hpp"
#include "granwave/analysis/time_of_flight.hpp"
#include "granwave/config/input.hpp"
#include "granwave/io/run_file.hpp"

namespace granwave {

// What analyze needs to know about the run besides its signals, read from the stored
// input: particle density, the source layer and the direction of the source velocity.
struct RunFacts {
  double density = 2000.0;
  int source_layer = 1;
  int source_axis = 2;  // 0, 1, 2 = x, y, z: the largest |source.velocity| component
};
// `origin` names the run file in error messages.
RunFacts run_facts(const std::string& stored_toml, const std::string& origin);

struct TimeOfFlightReport {
  std::vector<int> layer;  // the layers analysed (all mobile layers inside the window)
  std::vector<double> z;   // m, distance from the source layer
  std::vector<Arrival> arrival;
  std::vector<double> max_amplitude;  // max |s| in the window
  std::vector<double> local_speed;    // m/s
  std::vector<double> wavelength;     // m, from local_speed and the dispersion fit
  FlightSpeeds speed{};               // fits over analysis.fit_layers
};

struct DispersionReport {
  int first_layer = 0, last_layer = 0;
  DispersionImage image;
  std::vector<double> ridge_omega;  // rad/s per wave-number bin
  double omega0 = 0.0, speed_k0 = 0.0;
  double omega0_negative = 0.0;  // the same fit on the k < 0 bins
  double omega0_theory = 0.0;    // 2 V / l0 with V from the stiffness tensor
  MeanWavenumber mean;
  std::vector<std::pair<double, double>> gaps;
};

struct FrequencySpaceReport {
  std::vector<double> frequency;  // Hz, bins 0 .. T/2 of the whole record
  std::vector<double> power;      // [F, L] row-major
};

using StiffnessReport = BulkStiffness;

struct AnalysisReport {
  std::string file, field;
  bool run_complete = false;
  double layer_spacing = 0.0, sample_interval = 0.0;
  std::size_t window_samples = 0;  // samples 0 .. window_samples-1 are analysed
  int layers = 0;
  int source_layer = 1;
  std::array<int, 2> fit_layers{}, srt_layers{};
  std::size_t srt_samples = 0;
  AnalysisInput settings;
  TimeOfFlightReport tof;
  DispersionReport dispersion;
  FrequencySpaceReport frequency_space;
  SpectralRatio srt;
  double srt_vp_low = 0.0, srt_inv_q_mean = 0.0;
  StiffnessReport stiffness;
  int damping_receiver = 0;
  double damping_ratio = 0.0;
};

// Throws InputError (naming `run.file` and the analysis key) for settings that do not fit
// the run: a missing field, layers outside the bar, a window longer than the record.
AnalysisReport analyze_run(const RunFileContents& run, const std::string& file,
                           const RunFacts& facts, const AnalysisInput& settings);

// Writes `report` to /analysis of the run file (replacing an earlier one): staged in
// /analysis_new, which is renamed only once complete.
void write_analysis(const std::string& path, const AnalysisReport& report);
// The --json object (docs/analysis.md) and the human summary.
std::string analysis_json(const AnalysisReport& report);
std::string analysis_summary(const AnalysisReport& report);

}  // namespace granwave
