// analyze_run: one run file's signals and contact network through the analysis layer.
#include "granwave/reports/analysis_report.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "granwave/analysis/spectrum.hpp"

namespace granwave {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Signals {
  std::size_t samples = 0, layers = 0;
  std::vector<double> data;  // [T, L]
  double at(std::size_t t, std::size_t l) const { return data[t * layers + l]; }
  std::vector<double> column(std::size_t l, std::size_t n) const {
    std::vector<double> out(n);
    for (std::size_t t = 0; t < n; ++t) out[t] = at(t, l);
    return out;
  }
};

// Stresses and potential energies carry the static load of the packing; the wave is the
// change from t = 0 (thesis Fig. 4.15: sigma(t) - sigma(0)).
bool has_static_part(const std::string& field) {
  return field.starts_with("sigma_") || field == "epot";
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
  if (has_static_part(field) && s.samples > 0)
    for (std::size_t t = s.samples; t-- > 0;)
      for (std::size_t l = 0; l < s.layers; ++l) s.data[t * s.layers + l] -= s.data[l];
  return s;
}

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

std::string auto_field(const RunFacts& facts) {
  return std::string("v_") + static_cast<char>('x' + facts.source_axis);
}

// Long-wavelength speed the field's branch should have: P for z polarisation, S for x/y.
double theory_speed(const std::string& field, const ElasticWaveSpeeds& v) {
  if (field == "u_z" || field == "v_z" || field == "sigma_zz") return v.vp_z;
  if (field == "u_x" || field == "v_x" || field == "u_y" || field == "v_y" || field == "sigma_xz" ||
      field == "sigma_yz")
    return v.vs_z;
  return kNaN;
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
  AnalysisReport r;
  r.file = file;
  r.settings = settings;
  r.run_complete = run.complete;
  r.field = settings.field == "auto" ? auto_field(facts) : settings.field;
  const Signals s = field_signals(run, file, r.field);
  const int layers = static_cast<int>(s.layers);
  r.layers = layers;
  if (s.samples < 8) throw std::runtime_error(file + ": fewer than 8 samples to analyse");
  r.sample_interval =
      (run.time.back() - run.time.front()) / static_cast<double>(run.time.size() - 1);
  r.layer_spacing = run.packing.layer_spacing;
  r.source_layer = facts.source_layer;
  r.fit_layers = layer_pair(settings.fit_layers, layers, file, "analysis.fit_layers", true);
  r.srt_layers = layer_pair(settings.srt_layers, layers, file, "analysis.srt_layers", true);
  const std::array<int, 2> dispersion =
      layer_pair(settings.dispersion_layers, layers, file, "analysis.dispersion_layers", true);
  const double dt = r.sample_interval;

  // Mobile layers: those with at least one particle that is not fixed.
  std::vector<char> mobile(s.layers, 0);
  for (std::size_t i = 0; i < run.packing.id.size(); ++i)
    if (!run.packing.fixed[i]) mobile[static_cast<std::size_t>(run.packing.layer[i])] = 1;
  int last_mobile = layers - 1;
  while (last_mobile > 0 && !mobile[static_cast<std::size_t>(last_mobile)]) --last_mobile;

  const PackingRecord& p = run.packing;
  r.stiffness = bulk_stiffness(p.radius, p.layer, p.fixed, run.contacts.pairs, run.contacts.branch,
                               run.contacts.kn, run.contacts.kt,
                               (p.box_hi[0] - p.box_lo[0]) * (p.box_hi[1] - p.box_lo[1]),
                               p.layer_spacing, facts.density);

  // Window: up to the arrival of the front at the far end, where the reflection begins.
  double largest = 0.0;
  for (double x : s.data) largest = std::max(largest, std::abs(x));
  r.window_samples = s.samples;
  std::size_t front_at_end = s.samples;
  for (std::size_t t = 0; t < s.samples; ++t)
    if (std::abs(s.at(t, static_cast<std::size_t>(last_mobile))) > 0.01 * largest) {
      front_at_end = t;
      break;
    }
  // A weak (damped) front may stay below that threshold: also predict its arrival from
  // the line fitted to the 5 % arrival times over the fit layers (whole record).
  {
    std::vector<double> t5, z5;
    for (int l = r.fit_layers[0]; l <= r.fit_layers[1]; ++l) {
      const double t = arrival_of(s.column(static_cast<std::size_t>(l), s.samples), dt,
                                  settings.arrival_threshold)
                           .time_5;
      if (std::isnan(t)) continue;
      t5.push_back(t);
      z5.push_back(run.layer_z[static_cast<std::size_t>(l)]);
    }
    if (t5.size() >= 2) {
      const LineFit line = fit_line(t5, z5);
      const double t_end =
          (run.layer_z[static_cast<std::size_t>(last_mobile)] - line.intercept) / line.slope;
      if (line.slope > 0.0 && t_end > 0.0 && t_end / dt < static_cast<double>(front_at_end))
        front_at_end = static_cast<std::size_t>(t_end / dt);
    }
  }
  // Motion that is not the pulse (a packing not quite at rest) can fake both arrivals. No
  // front outruns the fastest continuum speed by much, so the window is never cut below
  // the time 1.2 times that speed needs to cross the bar.
  const ElasticWaveSpeeds& v = r.stiffness.speed;
  const double fastest = std::max({v.vp_z, v.vs_z, v.vp_x});
  if (fastest > 0.0) {
    const double crossing = (run.layer_z[static_cast<std::size_t>(last_mobile)] -
                             run.layer_z[static_cast<std::size_t>(r.source_layer)]) /
                            (1.2 * fastest);
    front_at_end =
        std::max(front_at_end, std::min(s.samples, static_cast<std::size_t>(crossing / dt)));
  }
  if (settings.window > 0.0) {
    const double n = std::floor(settings.window / dt + 0.5) + 1.0;
    if (n > static_cast<double>(s.samples))
      throw InputError(file, 0, "analysis.window",
                       "is longer than the record (" + std::to_string(run.time.back()) + " s)");
    r.window_samples = static_cast<std::size_t>(n);
  } else if (front_at_end < s.samples) {
    r.window_samples = std::max<std::size_t>(front_at_end, 8);
  }
  const std::size_t window = r.window_samples;

  // Time of flight over every mobile layer.
  const double z_source = run.layer_z[static_cast<std::size_t>(r.source_layer)];
  for (int l = 0; l < layers; ++l) {
    if (!mobile[static_cast<std::size_t>(l)]) continue;
    const std::vector<double> column = s.column(static_cast<std::size_t>(l), window);
    r.tof.layer.push_back(l);
    r.tof.z.push_back(run.layer_z[static_cast<std::size_t>(l)] - z_source);
    r.tof.arrival.push_back(arrival_of(column, dt, settings.arrival_threshold));
    double top = 0.0;
    for (double x : column) top = std::max(top, std::abs(x));
    r.tof.max_amplitude.push_back(top);
  }
  std::vector<Arrival> fitted;
  std::vector<double> fitted_z, peak_times;
  for (std::size_t i = 0; i < r.tof.layer.size(); ++i) {
    peak_times.push_back(r.tof.arrival[i].peak_time);
    if (r.tof.layer[i] < r.fit_layers[0] || r.tof.layer[i] > r.fit_layers[1]) continue;
    fitted.push_back(r.tof.arrival[i]);
    fitted_z.push_back(r.tof.z[i]);
  }
  r.tof.speed = flight_speeds(fitted, fitted_z);
  r.tof.local_speed = local_speeds(peak_times, r.tof.z);

  // Dispersion relation over the window and the chosen layers.
  DispersionReport& d = r.dispersion;
  d.first_layer = dispersion[0];
  d.last_layer = dispersion[1];
  const std::size_t columns = static_cast<std::size_t>(d.last_layer - d.first_layer + 1);
  std::vector<double> block(window * columns);
  for (std::size_t t = 0; t < window; ++t)
    for (std::size_t c = 0; c < columns; ++c)
      block[t * columns + c] = s.at(t, c + static_cast<std::size_t>(d.first_layer));
  d.image = dispersion_image(block, window, columns, dt, r.layer_spacing);
  d.ridge_omega = ridge(d.image, settings.phi);
  d.omega0 = fit_sine_branch(d.image, d.ridge_omega, r.layer_spacing);
  d.omega0_negative = fit_sine_branch(d.image, d.ridge_omega, r.layer_spacing, true);
  d.speed_k0 = d.omega0 * r.layer_spacing / 2.0;
  d.mean = mean_wavenumber(d.image, settings.cutoff_factor);
  d.gaps = band_gaps(d.mean);
  for (double v : r.tof.local_speed)
    r.tof.wavelength.push_back(wavelength_from_speed(v, d.speed_k0, r.layer_spacing));

  // Frequency-space diagram over the whole record.
  r.frequency_space.frequency.resize(positive_bins(s.samples));
  const std::vector<double> f = fft_frequencies(s.samples, dt);
  std::copy_n(f.begin(), r.frequency_space.frequency.size(), r.frequency_space.frequency.begin());
  r.frequency_space.power = power_spectra(s.data, s.samples, s.layers, dt);

  // Spectral ratio: the record until the reflection is back at the far receiver.
  r.srt_samples = s.samples;
  if (settings.window > 0.0) {
    r.srt_samples = window;
  } else if (front_at_end < s.samples) {
    const auto far = static_cast<std::size_t>(r.srt_layers[1]);
    const double arrival = first_lobe_time(s.column(far, window), dt).value_or(0.0) / dt;
    const double back = 2.0 * static_cast<double>(front_at_end) - arrival;
    r.srt_samples = std::min(s.samples, static_cast<std::size_t>(std::max(back, 8.0)));
  }
  SpectralRatioOptions options;
  options.noise_floor = settings.noise_floor;
  const double dx = run.layer_z[static_cast<std::size_t>(r.srt_layers[1])] -
                    run.layer_z[static_cast<std::size_t>(r.srt_layers[0])];
  r.srt = spectral_ratio(s.column(static_cast<std::size_t>(r.srt_layers[0]), r.srt_samples),
                         s.column(static_cast<std::size_t>(r.srt_layers[1]), r.srt_samples), dt, dx,
                         options);
  r.srt_vp_low = r.srt_inv_q_mean = kNaN;
  if (!r.srt.frequency.empty()) {
    const std::size_t low = std::min<std::size_t>(5, r.srt.frequency.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < low; ++i) sum += r.srt.phase_velocity[i];
    r.srt_vp_low = sum / static_cast<double>(low);
    sum = 0.0;
    for (double q : r.srt.inv_q) sum += q;
    r.srt_inv_q_mean = sum / static_cast<double>(r.srt.inv_q.size());
  }

  d.omega0_theory = 2.0 * theory_speed(r.field, r.stiffness.speed) / r.layer_spacing;

  // Damping ratio: first-lobe amplitude at the source over that at the last fitted layer.
  r.damping_receiver = r.fit_layers[1];
  auto lobe = [&](int layer) {
    const auto it = std::find(r.tof.layer.begin(), r.tof.layer.end(), layer);
    return it == r.tof.layer.end()
               ? kNaN
               : std::abs(
                     r.tof.arrival[static_cast<std::size_t>(it - r.tof.layer.begin())].peak_value);
  };
  r.damping_ratio = lobe(r.source_layer) / lobe(r.damping_receiver);
  return r;
}

}  // namespace granwave
