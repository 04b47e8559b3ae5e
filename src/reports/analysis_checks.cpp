// What analyze derives from the bar's length (the default layer ranges), how it names the
// settings its products are filed under, and the check of the speeds it measured.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>

#include "analysis_steps.hpp"
#include "granwave/reports/analysis_report.hpp"

namespace granwave {
namespace {

int scaled(int layers, double fraction) {
  return static_cast<int>(std::lround(fraction * static_cast<double>(layers)));
}

std::string layer_list(const std::vector<int>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + std::to_string(v[i]);
  return out + "]";
}

std::string number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// Why `value` is not a physical speed, or "" if it may be one. No front outruns the
// fastest continuum speed by much (dispersion makes the lattice slower, not faster), so
// 1.5 times it is a generous bound; NaN (no such value) is not judged.
std::string unphysical(const char* name, double value, double fastest) {
  char b[160];
  if (value <= 0.0 || std::isinf(value)) {
    std::snprintf(b, sizeof b, "%s = %.2f m/s is not a physical speed", name, value);
  } else if (fastest > 0.0 && value > 1.5 * fastest) {
    std::snprintf(b, sizeof b,
                  "%s = %.2f m/s is not a physical speed (over 1.5 x the fastest continuum "
                  "speed, %.2f m/s)",
                  name, value, fastest);
  } else {
    return {};
  }
  return b;
}

}  // namespace

DerivedLayers derived_analysis_layers(int layers, int source_layer, const std::string& file) {
  if (layers < kMinimumAnalysisLayers)
    throw InputError(file, 0, "analysis.fit_layers",
                     "the bar has " + std::to_string(layers) + " layers, too short to analyse (" +
                         "at least " + std::to_string(kMinimumAnalysisLayers) + " needed)");
  DerivedLayers d;
  const int first = std::max(scaled(layers, 1.0 / 20.0), source_layer + 1);
  d.fit = {first, std::max(scaled(layers, 3.0 / 4.0), first + 2)};
  d.srt = {first, std::max(scaled(layers, 3.0 / 20.0), first + 2)};
  if (d.fit[1] >= layers || d.srt[1] >= layers)
    throw InputError(file, 0, "analysis.fit_layers",
                     "the bar has " + std::to_string(layers) + " layers, too few past the " +
                         "source layer " + std::to_string(source_layer) +
                         " to derive the layer ranges: set analysis.fit_layers and " +
                         "analysis.srt_layers");
  return d;
}

std::string analysis_settings_text(const AnalysisInput& a) {
  std::ostringstream s;
  s << "fit_layers = " << layer_list(a.fit_layers.value_or(std::vector<int>{})) << "\n"
    << "srt_layers = " << layer_list(a.srt_layers.value_or(std::vector<int>{})) << "\n"
    << "dispersion_layers = " << layer_list(a.dispersion_layers) << "\n"
    << "window = " << number(a.window) << "\n"
    << "phi = " << number(a.phi) << "\n"
    << "cutoff_factor = " << number(a.cutoff_factor) << "\n"
    << "noise_floor = " << number(a.noise_floor) << "\n"
    << "arrival_threshold = " << number(a.arrival_threshold) << "\n";
  return s.str();
}

std::string analysis_tag(const AnalysisInput& settings) {
  // FNV-1a: stable across builds and platforms, unlike std::hash.
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : analysis_settings_text(settings)) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char tag[16];
  std::snprintf(tag, sizeof tag, "%08x", static_cast<unsigned>((h >> 32) ^ (h & 0xffffffffu)));
  return tag;
}

namespace analysis_steps {

void check_speeds(AnalysisReport& r) {
  const ElasticWaveSpeeds& c = r.stiffness.speed;
  const double fastest = std::max({c.vp_z, c.vs_z, c.vp_x});
  const std::string bar = "source layer " + std::to_string(r.source_layer) + ", bar of " +
                          std::to_string(r.layers) + " layers";
  const std::string fit = ": the fit layers " + std::to_string(r.fit_layers[0]) + ".." +
                          std::to_string(r.fit_layers[1]) + " (" + bar +
                          ") may lie too close to the source or reach past the reflection or "
                          "the window's end (set analysis.fit_layers)";
  const FlightSpeeds& v = r.tof.speed;
  for (const auto& [name, value] :
       {std::pair{"v_m", v.peak}, {"v_5", v.at_5}, {"v_10", v.at_10}, {"v_0", v.zero}})
    if (const std::string why = unphysical(name, value, fastest); !why.empty())
      r.warnings.push_back(why + fit);
  if (const std::string why = unphysical("v(k->0)", r.dispersion.speed_k0, fastest); !why.empty())
    r.warnings.push_back(why + ": the dispersion layers " +
                         std::to_string(r.dispersion.first_layer) + ".." +
                         std::to_string(r.dispersion.last_layer) +
                         " may hold too little of the wave (set analysis.dispersion_layers)");
  if (const std::string why = unphysical("v_p(low)", r.srt_vp_low, fastest); !why.empty())
    r.warnings.push_back(why + ": the receivers " + std::to_string(r.srt_layers[0]) + "/" +
                         std::to_string(r.srt_layers[1]) + " (" + bar +
                         ") may lie too close to the source or past the reflection "
                         "(set analysis.srt_layers)");
}

}  // namespace analysis_steps
}  // namespace granwave
