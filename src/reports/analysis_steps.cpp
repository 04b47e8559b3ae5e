// The products of analyze_run, one step each: time of flight, dispersion relation,
// frequency-space diagram, spectral ratio and damping ratio (docs/analysis.md).
#include "analysis_steps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "granwave/analysis/spectrum.hpp"

namespace granwave::analysis_steps {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Long-wavelength speed the field's branch should have: P for z polarisation, S for x/y.
double theory_speed(const std::string& field, const ElasticWaveSpeeds& v) {
  if (field == "u_z" || field == "v_z" || field == "sigma_zz") return v.vp_z;
  if (field == "u_x" || field == "v_x" || field == "u_y" || field == "v_y" || field == "sigma_xz" ||
      field == "sigma_yz")
    return v.vs_z;
  return kNaN;
}

double mean_of_first(const std::vector<double>& values, std::size_t n) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += values[i];
  return sum / static_cast<double>(n);
}

}  // namespace

void measure_time_of_flight(const Signals& s, const RunFileContents& run,
                            const MobileLayers& layers, AnalysisReport& r) {
  const double z_source = run.layer_z[static_cast<std::size_t>(r.source_layer)];
  for (int l = 0; l < r.layers; ++l) {
    if (!layers.mobile[static_cast<std::size_t>(l)]) continue;
    const std::vector<double> column = s.column(static_cast<std::size_t>(l), r.window_samples);
    r.tof.layer.push_back(l);
    r.tof.z.push_back(run.layer_z[static_cast<std::size_t>(l)] - z_source);
    r.tof.arrival.push_back(arrival_of(column, r.sample_interval, r.settings.arrival_threshold));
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
}

// Needs the time of flight's local speeds, which it turns into wavelengths.
void measure_dispersion(const Signals& s, const std::array<int, 2>& layers, AnalysisReport& r) {
  DispersionReport& d = r.dispersion;
  d.first_layer = layers[0];
  d.last_layer = layers[1];
  const std::size_t window = r.window_samples;
  const std::size_t columns = static_cast<std::size_t>(d.last_layer - d.first_layer + 1);
  std::vector<double> block(window * columns);
  for (std::size_t t = 0; t < window; ++t)
    for (std::size_t c = 0; c < columns; ++c)
      block[t * columns + c] = s.at(t, c + static_cast<std::size_t>(d.first_layer));
  d.image = dispersion_image(block, window, columns, r.sample_interval, r.layer_spacing);
  d.ridge_omega = ridge(d.image, r.settings.phi);
  const SineBranchFit fit = checked_sine_branch(d.image, d.ridge_omega, r.layer_spacing);
  d.omega0 = fit.omega0;
  d.omega0_refusal = fit.refusal;
  if (!fit.refusal.empty())
    r.warnings.push_back("dispersion: omega0, v(k->0) and the wavelengths are not reported: " +
                         fit.refusal);
  d.omega0_negative = checked_sine_branch(d.image, d.ridge_omega, r.layer_spacing, true).omega0;
  d.speed_k0 = d.omega0 * r.layer_spacing / 2.0;
  d.mean = mean_wavenumber(d.image, r.settings.cutoff_factor);
  d.gaps = band_gaps(d.mean);
  for (double v : r.tof.local_speed)
    r.tof.wavelength.push_back(wavelength_from_speed(v, d.speed_k0, r.layer_spacing));
  d.omega0_theory = 2.0 * theory_speed(r.field, r.stiffness.speed) / r.layer_spacing;
}

// Over the whole record, not the window.
void measure_frequency_space(const Signals& s, AnalysisReport& r) {
  r.frequency_space.frequency.resize(positive_bins(s.samples));
  const std::vector<double> f = fft_frequencies(s.samples, r.sample_interval);
  std::copy_n(f.begin(), r.frequency_space.frequency.size(), r.frequency_space.frequency.begin());
  r.frequency_space.power = power_spectra(s.data, s.samples, s.layers, r.sample_interval);
}

// Over the record until the reflection is back at the far receiver.
void measure_spectral_ratio(const Signals& s, const RunFileContents& run, std::size_t front_at_end,
                            AnalysisReport& r) {
  const double dt = r.sample_interval;
  const auto near = static_cast<std::size_t>(r.srt_layers[0]);
  const auto far = static_cast<std::size_t>(r.srt_layers[1]);
  r.srt_samples = s.samples;
  if (r.settings.window > 0.0) {
    r.srt_samples = r.window_samples;
  } else if (front_at_end < s.samples) {
    const double arrival = first_lobe_time(s.column(far, r.window_samples), dt).value_or(0.0) / dt;
    const double back = 2.0 * static_cast<double>(front_at_end) - arrival;
    r.srt_samples = std::min(s.samples, static_cast<std::size_t>(std::max(back, 8.0)));
  }
  SpectralRatioOptions options;
  options.noise_floor = r.settings.noise_floor;
  const double dx = run.layer_z[far] - run.layer_z[near];
  r.srt =
      spectral_ratio(s.column(near, r.srt_samples), s.column(far, r.srt_samples), dt, dx, options);
  r.srt_vp_low = r.srt_inv_q_mean = kNaN;
  if (!r.srt.frequency.empty()) {
    r.srt_vp_low =
        mean_of_first(r.srt.phase_velocity, std::min<std::size_t>(5, r.srt.frequency.size()));
    r.srt_inv_q_mean = mean_of_first(r.srt.inv_q, r.srt.inv_q.size());
  }
}

// First-lobe amplitude at the source over that at the last fitted layer. A source layer
// held fixed (a layer shift of layer 0) has no lobe: the first analysed layer past it
// stands in.
void measure_damping(AnalysisReport& r) {
  r.damping_receiver = r.fit_layers[1];
  const std::vector<int>& layers = r.tof.layer;
  r.damping_source = r.source_layer;
  if (std::find(layers.begin(), layers.end(), r.source_layer) == layers.end()) {
    const auto past = std::upper_bound(layers.begin(), layers.end(), r.source_layer);
    if (past != layers.end()) r.damping_source = *past;
  }
  auto lobe = [&](int layer) {
    const auto it = std::find(layers.begin(), layers.end(), layer);
    return it == layers.end()
               ? kNaN
               : std::abs(r.tof.arrival[static_cast<std::size_t>(it - layers.begin())].peak_value);
  };
  r.damping_ratio = lobe(r.damping_source) / lobe(r.damping_receiver);
}

}  // namespace granwave::analysis_steps
