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
  std::string source_type = "velocity_pulse";
  std::string source_wall = "z_lower";  // wall_cosine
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
  std::vector<double> ridge_omega;      // rad/s per wave-number bin
  double omega0 = 0.0, speed_k0 = 0.0;  // NaN when the sine fit is refused
  std::string omega0_refusal;           // why; empty when omega0 is reported
  double omega0_negative = 0.0;         // the same fit on the k < 0 bins (NaN if refused)
  double omega0_theory = 0.0;           // 2 V / l0 with V from the stiffness tensor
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
  bool fit_layers_derived = false, srt_layers_derived = false;  // from the bar's length
  std::size_t srt_samples = 0;
  AnalysisInput settings;  // with the layer ranges as used (derived ones filled in)
  TimeOfFlightReport tof;
  DispersionReport dispersion;
  FrequencySpaceReport frequency_space;
  SpectralRatio srt;
  double srt_vp_low = 0.0, srt_inv_q_mean = 0.0;
  StiffnessReport stiffness;
  int damping_source = 1;  // the source layer, or the first analysed one past a fixed source
  int damping_receiver = 0;
  double damping_ratio = 0.0;
  std::vector<std::string> warnings;  // results that are not physical, and the likely cause
};

// The fewest layers a bar may have for analyze: the fits, the spectral ratio and the
// dispersion transform need a few layers clear of the source.
inline constexpr int kMinimumAnalysisLayers = 8;

// analysis.fit_layers and analysis.srt_layers when [analysis] leaves them unset, from the
// bar's `layers` (docs/input-reference.md): [round(L/20), round(3L/4)] and
// [round(L/20), round(3L/20)], so [10, 150] and [10, 30] for the 200-layer bar, the first
// layer kept past `source_layer` and each range at least 3 layers long. Throws InputError
// naming `file`, the key and the bar's length when the bar is shorter than
// kMinimumAnalysisLayers.
struct DerivedLayers {
  std::array<int, 2> fit{}, srt{};
};
DerivedLayers derived_analysis_layers(int layers, int source_layer, const std::string& file);

// Throws InputError (naming `run.file` and the analysis key) for settings that do not fit
// the run: a missing field, layers outside the bar, a window longer than the record, a bar
// too short. Results that come out unphysical (a speed <= 0) are listed in `warnings`.
AnalysisReport analyze_run(const RunFileContents& run, const std::string& file,
                           const RunFacts& facts, const AnalysisInput& settings);

// The effective [analysis] settings other than the field, one `key = value` line each in a
// fixed order (stored with the products), and the tag the products are filed under: eight
// hex digits of a hash of that text, so the same settings always get the same tag.
std::string analysis_settings_text(const AnalysisInput& settings);
std::string analysis_tag(const AnalysisInput& settings);

// Who made the analysis file and of which run (its root attributes).
struct AnalysisFileHeader {
  std::string granwave_version;  // of this analyze
  std::string run_file;          // the run file's path as given
  std::string run_input;         // the run's stored input
};

// Adds `report` to the analysis file `path` (docs/file-format.md "Analysis file") under
// /analysis/<field>/<tag>, pointing /analysis/<field>/latest at it; the products of other
// fields and settings already in the file are kept, those of the same field and settings
// replaced. Staged: the new file is written beside `path` and renamed over it only when
// complete. An existing `path` of another kind is refused (FileKindError); one that holds
// the analyses of another run (a different stored input) is started afresh, which
// `*replaced_other_run` reports. Returns the group written ("/analysis/v_z/1a2b3c4d").
std::string write_analysis_file(const std::string& path, const AnalysisFileHeader& header,
                                const AnalysisReport& report, bool* replaced_other_run);
// The --json object (docs/analysis.md) and the human summary. `group` is what
// write_analysis_file returned and `analysis_file` its path.
std::string analysis_json(const AnalysisReport& report, const std::string& analysis_file,
                          const std::string& group);
std::string analysis_summary(const AnalysisReport& report);

}  // namespace granwave
