// The analysis report as the groups of the analysis file, as the --json object and as text.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "analysis_groups.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/reports/analysis_report.hpp"
#include "granwave/reports/json_output.hpp"

namespace granwave {
namespace {

void put(hid_t group, const std::string& name, const std::vector<double>& values, const char* units,
         std::vector<hsize_t> dims = {}) {
  if (dims.empty()) dims = {values.size()};
  h5::Dataset d = h5::write_dataset<double>(group, name, values, dims);
  if (units != nullptr) h5::write_string_attribute(d.get(), "units", units);
}

void put_attribute(hid_t group, const std::string& name, double value) {
  h5::write_double_attribute(group, name, value);
}

std::vector<double> member(const std::vector<Arrival>& a, double Arrival::*field) {
  std::vector<double> out;
  for (const Arrival& x : a) out.push_back(x.*field);
  return out;
}

void write_tof(hid_t parent, const AnalysisReport& r) {
  h5::Group g = h5::open_or_create_group(parent, "tof");
  const TimeOfFlightReport& t = r.tof;
  const std::vector<std::int32_t> layer(t.layer.begin(), t.layer.end());
  h5::write_dataset<std::int32_t>(g.get(), "layer", layer, {layer.size()});
  put(g.get(), "distance", t.z, "m");
  put(g.get(), "peak_time", member(t.arrival, &Arrival::peak_time), "s");
  put(g.get(), "peak_value", member(t.arrival, &Arrival::peak_value), nullptr);
  put(g.get(), "time_5", member(t.arrival, &Arrival::time_5), "s");
  put(g.get(), "time_10", member(t.arrival, &Arrival::time_10), "s");
  put(g.get(), "zero_time", member(t.arrival, &Arrival::zero_time), "s");
  put(g.get(), "max_amplitude", t.max_amplitude, nullptr);
  put(g.get(), "local_speed", t.local_speed, "m/s");
  put(g.get(), "wavelength", t.wavelength, "m");
  put_attribute(g.get(), "speed_peak", t.speed.peak);
  put_attribute(g.get(), "speed_5", t.speed.at_5);
  put_attribute(g.get(), "speed_10", t.speed.at_10);
  put_attribute(g.get(), "speed_zero", t.speed.zero);
  h5::write_int_attribute(g.get(), "fit_first_layer", r.fit_layers[0]);
  h5::write_int_attribute(g.get(), "fit_last_layer", r.fit_layers[1]);
}

void write_dispersion(hid_t parent, const AnalysisReport& r) {
  h5::Group g = h5::open_or_create_group(parent, "dispersion");
  const DispersionReport& d = r.dispersion;
  put(g.get(), "frequency", d.image.frequency, "Hz");
  put(g.get(), "wavenumber", d.image.wavenumber, "1/m");
  std::vector<double> angular = d.image.wavenumber;
  for (double& k : angular) k *= 2.0 * M_PI;
  put(g.get(), "angular_wavenumber", angular, "rad/m");
  put(g.get(), "amplitude", d.image.amplitude, nullptr,
      {d.image.frequency.size(), d.image.wavenumber.size()});
  put(g.get(), "ridge_omega", d.ridge_omega, "rad/s");
  put(g.get(), "mean_frequency", d.mean.frequency, "Hz");
  put(g.get(), "mean_wavenumber", d.mean.wavenumber, "1/m");
  std::vector<double> gaps;
  for (const auto& [lo, hi] : d.gaps) gaps.insert(gaps.end(), {lo, hi});
  put(g.get(), "band_gaps", gaps, "Hz", {d.gaps.size(), 2});
  put_attribute(g.get(), "omega0", d.omega0);
  h5::write_string_attribute(g.get(), "omega0_refusal", d.omega0_refusal);
  put_attribute(g.get(), "omega0_negative", d.omega0_negative);
  put_attribute(g.get(), "omega0_theory", d.omega0_theory);
  put_attribute(g.get(), "speed_k0", d.speed_k0);
  put_attribute(g.get(), "cutoff", d.mean.cutoff);
  put_attribute(g.get(), "phi", r.settings.phi);
  h5::write_int_attribute(g.get(), "first_layer", d.first_layer);
  h5::write_int_attribute(g.get(), "last_layer", d.last_layer);
}

void write_frequency_space(hid_t parent, const AnalysisReport& r) {
  h5::Group g = h5::open_or_create_group(parent, "frequency_space");
  put(g.get(), "frequency", r.frequency_space.frequency, "Hz");
  put(g.get(), "power", r.frequency_space.power, nullptr,
      {r.frequency_space.frequency.size(), static_cast<hsize_t>(r.layers)});
}

void write_srt(hid_t parent, const AnalysisReport& r) {
  h5::Group g = h5::open_or_create_group(parent, "srt");
  const SpectralRatio& s = r.srt;
  put(g.get(), "frequency", s.frequency, "Hz");
  put(g.get(), "amplitude_1", s.amplitude_1, nullptr);
  put(g.get(), "amplitude_2", s.amplitude_2, nullptr);
  put(g.get(), "re_k", s.re_k, "rad/m");
  put(g.get(), "im_k", s.im_k, "rad/m");
  put(g.get(), "phase_velocity", s.phase_velocity, "m/s");
  put(g.get(), "group_velocity", s.group_velocity, "m/s");
  put(g.get(), "inv_q", s.inv_q, "1");
  h5::write_int_attribute(g.get(), "layer_1", r.srt_layers[0]);
  h5::write_int_attribute(g.get(), "layer_2", r.srt_layers[1]);
  h5::write_int64_attribute(g.get(), "samples", static_cast<std::int64_t>(r.srt_samples));
  put_attribute(g.get(), "vp_low", r.srt_vp_low);
  put_attribute(g.get(), "inv_q_mean", r.srt_inv_q_mean);
  put_attribute(g.get(), "vp_constant_q", s.constant_q_velocity);
  put_attribute(g.get(), "inv_q_constant_q", s.constant_q_inv_q);
}

void write_stiffness(hid_t parent, const AnalysisReport& r) {
  h5::Group g = h5::open_or_create_group(parent, "stiffness");
  const StiffnessReport& s = r.stiffness;
  put(g.get(), "C", std::vector<double>(s.c.c.begin(), s.c.c.end()), "Pa", {3, 3, 3, 3});
  put_attribute(g.get(), "vp_z", s.speed.vp_z);
  put_attribute(g.get(), "vs_z", s.speed.vs_z);
  put_attribute(g.get(), "vp_x", s.speed.vp_x);
  put_attribute(g.get(), "vs_x", s.speed.vs_x);
  put_attribute(g.get(), "bulk_density", s.bulk_density);
  put_attribute(g.get(), "volume", s.volume);
}

}  // namespace

namespace analysis_groups {

void write_products(hid_t g, const AnalysisReport& r) {
  h5::write_string_attribute(g, "field", r.field);
  h5::write_string_attribute(g, "settings", analysis_settings_text(r.settings));
  h5::write_int64_attribute(g, "window_samples", static_cast<std::int64_t>(r.window_samples));
  put_attribute(g, "window_end", static_cast<double>(r.window_samples - 1) * r.sample_interval);
  h5::write_int_attribute(g, "source_layer", r.source_layer);
  h5::write_int_attribute(g, "damping_source", r.damping_source);
  h5::write_int_attribute(g, "damping_receiver", r.damping_receiver);
  put_attribute(g, "damping_ratio", r.damping_ratio);
  h5::write_int_attribute(g, "run_complete", r.run_complete ? 1 : 0);
  put_attribute(g, "layer_spacing", r.layer_spacing);
  put_attribute(g, "sample_interval", r.sample_interval);
  write_tof(g, r);
  write_dispersion(g, r);
  write_frequency_space(g, r);
  write_srt(g, r);
  write_stiffness(g, r);
}

}  // namespace analysis_groups

std::string analysis_json(const AnalysisReport& r, const std::string& analysis_file,
                          const std::string& group) {
  const StiffnessReport& s = r.stiffness;
  JsonObject gaps = JsonObject::array();
  for (const auto& [low, high] : r.dispersion.gaps) gaps.push_back({low, high});
  const bool band = !r.srt.frequency.empty();
  JsonObject c = JsonObject::array();
  for (int a = 0; a < 3; ++a) {
    JsonObject ca = JsonObject::array();
    for (int b = 0; b < 3; ++b) {
      JsonObject cab = JsonObject::array();
      for (int k = 0; k < 3; ++k) {
        JsonObject cabk = JsonObject::array();
        for (int l = 0; l < 3; ++l) cabk.push_back(s.c(a, b, k, l));
        cab.push_back(cabk);
      }
      ca.push_back(cab);
    }
    c.push_back(ca);
  }
  const JsonObject json = {
      {"file", r.file},
      {"analysis_file", analysis_file},
      {"analysis_group", group},
      {"field", r.field},
      {"run_complete", r.run_complete},
      {"window_end", static_cast<double>(r.window_samples - 1) * r.sample_interval},
      {"tof",
       {{"speed_peak", r.tof.speed.peak},
        {"speed_5", r.tof.speed.at_5},
        {"speed_10", r.tof.speed.at_10},
        {"speed_zero", r.tof.speed.zero},
        {"fit_layers", {r.fit_layers[0], r.fit_layers[1]}}}},
      {"dispersion",
       {{"omega0", r.dispersion.omega0},
        {"omega0_refusal", r.dispersion.omega0_refusal},
        {"speed_k0", r.dispersion.speed_k0},
        {"omega0_negative", r.dispersion.omega0_negative},
        {"omega0_theory", r.dispersion.omega0_theory},
        {"band_gaps", gaps}}},
      {"srt",
       {{"layers", {r.srt_layers[0], r.srt_layers[1]}},
        {"band", {band ? r.srt.frequency.front() : NAN, band ? r.srt.frequency.back() : NAN}},
        {"vp_low", r.srt_vp_low},
        {"inv_q_mean", r.srt_inv_q_mean},
        {"vp_constant_q", r.srt.constant_q_velocity},
        {"inv_q_constant_q", r.srt.constant_q_inv_q}}},
      {"stiffness",
       {{"vp_z", s.speed.vp_z},
        {"vs_z", s.speed.vs_z},
        {"vp_x", s.speed.vp_x},
        {"vs_x", s.speed.vs_x},
        {"bulk_density", s.bulk_density},
        {"C", c}}},
      {"damping_ratio", r.damping_ratio},
      {"damping_layers", {r.damping_source, r.damping_receiver}},
      {"warnings", r.warnings}};
  return json_text(json) + "\n";
}

namespace {

// The dispersion line: a refused fit says so instead of printing NaN for omega0.
std::string dispersion_line(const DispersionReport& d) {
  char b[320];
  if (d.omega0_refusal.empty())
    std::snprintf(b, sizeof b,
                  "  dispersion: omega0 %.6g rad/s, v(k->0) %.2f m/s (theory 2V/l0 %.6g rad/s), "
                  "%zu band gaps\n",
                  d.omega0, d.speed_k0, d.omega0_theory, d.gaps.size());
  else
    std::snprintf(b, sizeof b,
                  "  dispersion: omega0 and v(k->0) not reported, the ridge is not a sine (see "
                  "the warning; theory 2V/l0 %.6g rad/s), %zu band gaps\n",
                  d.omega0_theory, d.gaps.size());
  return b;
}

}  // namespace

std::string analysis_summary(const AnalysisReport& r) {
  char head[1024], tail[1024];
  const StiffnessReport& s = r.stiffness;
  std::snprintf(head, sizeof head,
                "granwave analyze: %s, field %s, window %zu samples (to %.4g s)%s\n"
                "  time of flight, layers %d..%d: v_m %.2f, v_5 %.2f, v_10 %.2f, v_0 %.2f m/s\n",
                r.file.c_str(), r.field.c_str(), r.window_samples,
                static_cast<double>(r.window_samples - 1) * r.sample_interval,
                r.run_complete ? "" : " [run file incomplete]", r.fit_layers[0], r.fit_layers[1],
                r.tof.speed.peak, r.tof.speed.at_5, r.tof.speed.at_10, r.tof.speed.zero);
  std::snprintf(
      tail, sizeof tail,
      "  spectral ratio, layers %d/%d: band %.4g..%.4g Hz, v_p(low) %.2f m/s, mean 1/Q %.3g\n"
      "  stiffness tensor: V_pz %.2f, V_sz %.2f, V_px %.2f, V_sx %.2f m/s, rho_bulk %.2f kg/m^3\n"
      "  damping ratio (layer %d / layer %d): %.4g\n",
      r.srt_layers[0], r.srt_layers[1], r.srt.frequency.empty() ? NAN : r.srt.frequency.front(),
      r.srt.frequency.empty() ? NAN : r.srt.frequency.back(), r.srt_vp_low, r.srt_inv_q_mean,
      s.speed.vp_z, s.speed.vs_z, s.speed.vp_x, s.speed.vs_x, s.bulk_density, r.damping_source,
      r.damping_receiver, r.damping_ratio);
  return std::string(head) + dispersion_line(r.dispersion) + tail;
}

}  // namespace granwave
