// analyze_run: one run file's signals and contact network through the analysis layer,
// as a sequence of named steps (src/reports/analysis_steps.hpp).
#include "granwave/reports/analysis_report.hpp"

#include <toml++/toml.h>

#include <cmath>

#include "analysis_steps.hpp"
#include "granwave/io/state_validation.hpp"

namespace granwave {
namespace {

int resolve_layer(int index, int layers) { return index < 0 ? layers + index : index; }

std::array<int, 2> layer_pair(const std::vector<int>& pair, int layers, const std::string& file,
                              const std::string& key, bool ordered) {
  std::array<int, 2> out{resolve_layer(pair[0], layers), resolve_layer(pair[1], layers)};
  for (int l : out)
    if (l < 0 || l >= layers)
      throw InputError(file, 0, key,
                       "layer " + std::to_string(l) + " is outside the bar's " +
                           std::to_string(layers) + " layers");
  if (ordered && out[0] >= out[1])
    throw InputError(file, 0, key, "the first layer must come before the second");
  return out;
}

// The layer ranges as set, or derived from the bar's length where unset; checked.
void resolve_layer_ranges(AnalysisReport& r, const std::string& file) {
  AnalysisInput& a = r.settings;
  r.fit_layers_derived = !a.fit_layers;
  r.srt_layers_derived = !a.srt_layers;
  if (r.layers < kMinimumAnalysisLayers || r.fit_layers_derived || r.srt_layers_derived) {
    const DerivedLayers d = derived_analysis_layers(r.layers, r.source_layer, file);
    if (!a.fit_layers) a.fit_layers = std::vector<int>(d.fit.begin(), d.fit.end());
    if (!a.srt_layers) a.srt_layers = std::vector<int>(d.srt.begin(), d.srt.end());
  }
  r.fit_layers = layer_pair(*a.fit_layers, r.layers, file, "analysis.fit_layers", true);
  r.srt_layers = layer_pair(*a.srt_layers, r.layers, file, "analysis.srt_layers", true);
  if (r.fit_layers[1] - r.fit_layers[0] < 2)
    throw InputError(file, 0, "analysis.fit_layers",
                     "the speed fits need at least 3 layers, got " +
                         std::to_string(r.fit_layers[0]) + ".." + std::to_string(r.fit_layers[1]));
}

std::string auto_field(const RunFacts& facts) {
  return std::string("v_") + static_cast<char>('x' + facts.source_axis);
}

}  // namespace

RunFacts run_facts(const std::string& stored_toml, const std::string& origin) {
  toml::table root;
  try {
    root = toml::parse(stored_toml, origin);
  } catch (const toml::parse_error& e) {
    throw InputError(origin, 0, "",
                     "stored input is not valid TOML: " + std::string(e.description()));
  }
  RunFacts facts;
  facts.density = root["particles"]["density"].value_or(facts.density);
  const std::string type = root["source"]["type"].value_or(std::string("velocity_pulse"));
  facts.source_type = type;
  facts.source_wall = root["source"]["wall"].value_or(facts.source_wall);
  facts.source_layer = static_cast<int>(
      root["source"]["layer"].value_or<std::int64_t>(type == "layer_shift" ? 0 : 1));
  for (const char* key : {"velocity", "displacement"}) {
    const toml::array* v = root["source"][key].as_array();
    if (v == nullptr || v->size() != 3) continue;
    double best = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double x = std::abs(v->get(static_cast<std::size_t>(d))->value_or(0.0));
      if (x > best) {
        best = x;
        facts.source_axis = d;
      }
    }
    if (best > 0.0) break;
  }
  return facts;
}

AnalysisReport analyze_run(const RunFileContents& run, const std::string& file,
                           const RunFacts& facts, const AnalysisInput& settings) {
  using namespace analysis_steps;
  AnalysisReport r;
  r.file = file;
  r.settings = settings;
  r.run_complete = run.complete;
  r.field = settings.field == "auto" ? auto_field(facts) : settings.field;
  const Signals s = field_signals(run, file, r.field);
  r.layers = static_cast<int>(s.layers);
  if (s.samples < 8) throw std::runtime_error(file + ": fewer than 8 samples to analyse");
  r.sample_interval =
      (run.time.back() - run.time.front()) / static_cast<double>(run.time.size() - 1);
  r.layer_spacing = run.packing.layer_spacing;
  r.source_layer = facts.source_layer;
  resolve_layer_ranges(r, file);
  const std::array<int, 2> dispersion_layers =
      layer_pair(settings.dispersion_layers, r.layers, file, "analysis.dispersion_layers", true);

  const PackingRecord& p = run.packing;
  // /packing/contacts/pairs names particles by id; the tensor wants array positions.
  const std::vector<std::int64_t> pairs =
      pair_indices(p.id, run.contacts.pairs, {file, "/packing"});
  r.stiffness = bulk_stiffness(
      p.radius, p.layer, p.fixed, pairs, run.contacts.branch, run.contacts.kn, run.contacts.kt,
      (p.box_hi[0] - p.box_lo[0]) * (p.box_hi[1] - p.box_lo[1]), p.layer_spacing, facts.density);

  const MobileLayers mobile = mobile_layers(p, s.layers);
  const std::size_t front_at_end = front_at_far_end(s, run, r, mobile);
  choose_window(s, run, file, front_at_end, r);
  measure_time_of_flight(s, run, mobile, r);
  measure_dispersion(s, dispersion_layers, r);
  measure_frequency_space(s, r);
  measure_spectral_ratio(s, run, front_at_end, r);
  measure_damping(r);
  check_speeds(r);
  return r;
}

}  // namespace granwave
