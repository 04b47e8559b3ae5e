// The first steps of analyze_run: the field's signals, the layers that move, and the
// window of samples the products are computed over.
#include <algorithm>
#include <cmath>

#include "analysis_steps.hpp"
#include "granwave/io/file_error.hpp"

namespace granwave::analysis_steps {
namespace {

// Stresses and potential energies carry the static load of the packing; the wave is the
// change from t = 0 (thesis Fig. 4.15: sigma(t) - sigma(0)).
bool has_static_part(const std::string& field) {
  return field.starts_with("sigma_") || field == "epot";
}

// The predicted sample of the front's arrival at z_end, from the line through the
// arrival times of the fit layers over the whole record; `fallback` when there is none.
std::size_t predicted_arrival(const Signals& s, const RunFileContents& run, const AnalysisReport& r,
                              double z_end, std::size_t fallback) {
  const double dt = r.sample_interval;
  std::vector<double> t5, z5;
  for (int l = r.fit_layers[0]; l <= r.fit_layers[1]; ++l) {
    const double t = arrival_of(s.column(static_cast<std::size_t>(l), s.samples), dt,
                                r.settings.arrival_threshold)
                         .time_5;
    if (std::isnan(t)) continue;
    t5.push_back(t);
    z5.push_back(run.layer_z[static_cast<std::size_t>(l)]);
  }
  if (t5.size() < 2) return fallback;
  const LineFit line = fit_line(t5, z5);
  const double t_end = (z_end - line.intercept) / line.slope;
  if (line.slope > 0.0 && t_end > 0.0 && t_end / dt < static_cast<double>(fallback))
    return static_cast<std::size_t>(t_end / dt);
  return fallback;
}

}  // namespace

std::vector<double> Signals::column(std::size_t l, std::size_t n) const {
  std::vector<double> out(n);
  for (std::size_t t = 0; t < n; ++t) out[t] = at(t, l);
  return out;
}

Signals field_signals(const RunFileContents& run, const std::string& file,
                      const std::string& field) {
  const auto it = std::find(run.layer_fields.begin(), run.layer_fields.end(), field);
  if (it == run.layer_fields.end())
    throw InputError(file, 0, "analysis.field", "the run file has no /signals/" + field);
  Signals s;
  s.layers = run.layer_z.size();
  s.data = run.layer_data[static_cast<std::size_t>(it - run.layer_fields.begin())];
  s.samples = std::min(run.time.size(), s.layers ? s.data.size() / s.layers : 0);
  s.data.resize(s.samples * s.layers);
  for (std::size_t k = 0; k < s.data.size(); ++k)
    if (!std::isfinite(s.data[k]))
      throw FileError(file, "/signals/" + field,
                      "holds " + std::to_string(s.data[k]) + " at sample " +
                          std::to_string(k / s.layers) + ", layer " + std::to_string(k % s.layers) +
                          ": a run that blew up cannot be analysed");
  if (has_static_part(field) && s.samples > 0)
    for (std::size_t t = s.samples; t-- > 0;)
      for (std::size_t l = 0; l < s.layers; ++l) s.data[t * s.layers + l] -= s.data[l];
  return s;
}

MobileLayers mobile_layers(const PackingRecord& packing, std::size_t layers) {
  MobileLayers out;
  out.mobile.assign(layers, 0);
  for (std::size_t i = 0; i < packing.id.size(); ++i)
    if (!packing.fixed[i]) out.mobile[static_cast<std::size_t>(packing.layer[i])] = 1;
  out.last = static_cast<int>(layers) - 1;
  while (out.last > 0 && !out.mobile[static_cast<std::size_t>(out.last)]) --out.last;
  return out;
}

std::size_t front_at_far_end(const Signals& s, const RunFileContents& run, const AnalysisReport& r,
                             const MobileLayers& layers) {
  const auto last = static_cast<std::size_t>(layers.last);
  double largest = 0.0;
  for (double x : s.data) largest = std::max(largest, std::abs(x));
  std::size_t front = s.samples;
  for (std::size_t t = 0; t < s.samples; ++t)
    if (std::abs(s.at(t, last)) > 0.01 * largest) {
      front = t;
      break;
    }
  // A weak (damped) front may stay below that threshold: its arrival is also predicted.
  front = predicted_arrival(s, run, r, run.layer_z[last], front);
  // Motion that is not the pulse (a packing not quite at rest) can fake both arrivals. No
  // front outruns the fastest continuum speed by much, so the window is never cut below
  // the time 1.2 times that speed needs to cross the bar.
  const ElasticWaveSpeeds& v = r.stiffness.speed;
  const double fastest = std::max({v.vp_z, v.vs_z, v.vp_x});
  if (fastest > 0.0) {
    const double crossing =
        (run.layer_z[last] - run.layer_z[static_cast<std::size_t>(r.source_layer)]) /
        (1.2 * fastest);
    front = std::max(front,
                     std::min(s.samples, static_cast<std::size_t>(crossing / r.sample_interval)));
  }
  return front;
}

void choose_window(const Signals& s, const RunFileContents& run, const std::string& file,
                   std::size_t front_at_end, AnalysisReport& r) {
  r.window_samples = s.samples;
  if (r.settings.window > 0.0) {
    const double n = std::floor(r.settings.window / r.sample_interval + 0.5) + 1.0;
    if (n > static_cast<double>(s.samples))
      throw InputError(file, 0, "analysis.window",
                       "is longer than the record (" + std::to_string(run.time.back()) + " s)");
    r.window_samples = static_cast<std::size_t>(n);
  } else if (front_at_end < s.samples) {
    r.window_samples = std::max<std::size_t>(front_at_end, 8);
  }
}

}  // namespace granwave::analysis_steps
