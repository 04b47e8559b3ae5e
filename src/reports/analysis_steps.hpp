#pragma once
// The named steps of analyze_run (src/reports/analysis_report.cpp), in the order it calls
// them: the field's signals, the layers that move, the analysis window, then one step per
// product of the report. Internal to src/reports.
#include <cstddef>
#include <vector>

#include "granwave/reports/analysis_report.hpp"

namespace granwave::analysis_steps {

// One layer field of the run file, [samples, layers] row-major; a field that carries the
// static load (stresses, potential energy) is taken relative to t = 0.
struct Signals {
  std::size_t samples = 0, layers = 0;
  std::vector<double> data;
  double at(std::size_t t, std::size_t l) const { return data[t * layers + l]; }
  std::vector<double> column(std::size_t l, std::size_t n) const;
};

Signals field_signals(const RunFileContents& run, const std::string& file,
                      const std::string& field);

// Layers with at least one particle that is not fixed, and the last of them.
struct MobileLayers {
  std::vector<char> mobile;
  int last = 0;
};
MobileLayers mobile_layers(const PackingRecord& packing, std::size_t layers);

// The sample at which the front reaches the last mobile layer (where the reflection
// begins), or `s.samples` when it never does within the record.
std::size_t front_at_far_end(const Signals& s, const RunFileContents& run, const AnalysisReport& r,
                             const MobileLayers& layers);

// Number of samples analysed: analysis.window if given, else up to the front's arrival at
// the far end. Sets r.window_samples.
void choose_window(const Signals& s, const RunFileContents& run, const std::string& file,
                   std::size_t front_at_end, AnalysisReport& r);

void measure_time_of_flight(const Signals& s, const RunFileContents& run,
                            const MobileLayers& layers, AnalysisReport& r);
void measure_dispersion(const Signals& s, const std::array<int, 2>& layers, AnalysisReport& r);
void measure_frequency_space(const Signals& s, AnalysisReport& r);
void measure_spectral_ratio(const Signals& s, const RunFileContents& run, std::size_t front_at_end,
                            AnalysisReport& r);
void measure_damping(AnalysisReport& r);

}  // namespace granwave::analysis_steps

namespace granwave::analysis_steps {

// The speeds of the report that came out unphysical (<= 0 or infinite), each as one
// sentence naming the quantity and the likely cause. Sets r.warnings.
void check_speeds(AnalysisReport& r);

}  // namespace granwave::analysis_steps
