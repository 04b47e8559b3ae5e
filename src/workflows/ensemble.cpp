#include "granwave/workflows/ensemble.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "granwave/analysis/ensemble_statistics.hpp"
#include "granwave/analysis/fourier_magnitudes.hpp"
#include "granwave/analysis/time_of_flight.hpp"
#include "granwave/build_info.hpp"
#include "granwave/config/input.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

namespace {

int field_index(const std::string& field) {
  const auto& names = layer_field_names();
  for (std::size_t f = 0; f < names.size(); ++f)
    if (names[f] == field) return static_cast<int>(f);
  return -1;
}

// First-lobe speed over the layers the front crosses before any reflection can return.
double first_lobe_speed(const RealizationRecord& r) {
  std::vector<double> t, z;
  const int first = std::max(2, r.layers / 10), last = r.layers / 2;
  for (int l = first; l <= last; ++l) {
    std::vector<double> s(r.samples);
    for (int k = 0; k < r.samples; ++k) s[k] = r.signal[static_cast<std::size_t>(k) * r.layers + l];
    if (const auto arrival = first_lobe_time(s, r.interval)) {
      t.push_back(*arrival);
      z.push_back(r.layer_z[l]);
    }
  }
  if (t.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  return fit_line(t, z).slope;
}

// Relax, excite and record one realization on `group`; complete on its rank 0 only.
RealizationRecord run_realization(const Input& in, const std::string& field, int index,
                                  Communicator& group) {
  Simulation sim(in, group);
  RealizationRecord r;
  r.summary.index = index;
  r.summary.seed = static_cast<std::int64_t>(in.packing.polydispersity.seed);
  r.summary.relax = sim.prepare();
  r.input_toml = in.toml_text;
  r.field = field;
  r.interval = in.output.interval;
  r.layer_spacing = sim.packing().layer_spacing;
  r.layers = sim.packing().n_layers;
  r.layer_z = sim.reference_layer_z();
  const int f = field_index(field);
  auto keep = [&] {
    const Sample& s = sim.sample_on_root();
    r.time.push_back(sim.time());
    if (group.rank() == 0)  // the spectra are computed there
      for (int l = 0; l < r.layers; ++l) r.signal.push_back(s.layer(f, l));
    r.clapping.push_back(s.global(kClapping));
  };
  keep();
  sim.advance_sampled(keep);
  r.samples = static_cast<int>(r.time.size());
  r.summary.clapping = r.clapping.back();
  if (group.rank() == 0) {
    r.spectrum = time_fourier_magnitude(r.signal, r.samples, r.layers, r.interval);
    r.dispersion =
        space_time_fourier_magnitude(r.signal, r.samples, r.layers, r.interval, r.layer_spacing);
    r.summary.speed = first_lobe_speed(r);
  }
  return r;
}

void mean_and_stderr(const std::vector<RealizationRecord>& all,
                     std::vector<double> RealizationRecord::*member, std::vector<double>& mean,
                     std::vector<double>& stderr_out) {
  std::vector<std::span<const double>> series;
  for (const RealizationRecord& r : all) series.emplace_back(r.*member);
  MeanAndError m;
  try {
    m = mean_and_standard_error(series);
  } catch (const std::invalid_argument&) {
    throw std::runtime_error("realizations of different shapes");
  }
  mean = std::move(m.mean);
  stderr_out = std::move(m.standard_error);
}

}  // namespace

EnsembleRecord average_realizations(const std::vector<RealizationRecord>& all) {
  if (all.empty()) throw std::invalid_argument("an ensemble needs at least one realization");
  const RealizationRecord& first = all.front();
  EnsembleRecord e;
  e.field = first.field;
  e.samples = first.samples;
  e.layers = first.layers;
  e.time = first.time;
  e.layer_z = first.layer_z;
  e.frequency = signal_frequencies(first.samples, first.interval);
  e.wavenumber = signal_wavenumbers(first.layers, first.layer_spacing);
  for (const RealizationRecord& r : all) e.realizations.push_back(r.summary);
  mean_and_stderr(all, &RealizationRecord::signal, e.signal_mean, e.signal_stderr);
  mean_and_stderr(all, &RealizationRecord::clapping, e.clapping_mean, e.clapping_stderr);
  mean_and_stderr(all, &RealizationRecord::spectrum, e.spectrum_mean, e.spectrum_stderr);
  mean_and_stderr(all, &RealizationRecord::dispersion, e.dispersion_mean, e.dispersion_stderr);
  return e;
}

EnsembleOutcome run_ensemble(const EnsembleOptions& options, Communicator& world) {
  const Input base = load_input(options.input_file, options.overrides);
  if (!base.packing.polydispersity.enabled)
    throw base.error("packing.polydispersity",
                     "an ensemble varies the polydispersity seed: the input needs a "
                     "[packing.polydispersity] table");
  if (field_index(options.field) < 0)
    throw base.error("output", "--field '" + options.field + "' is not a layer signal");

  RealizationWork work;
  work.count = options.realizations;
  work.ranks_per_realization = options.ranks_per_realization;
  work.out = options.out;
  work.check_done = [&](int r, const std::string& part) {
    const Input in = load_input(options.input_file, seeded_overrides(options.overrides, base, r));
    const RealizationRecord done = read_realization_file(part);
    if (done.field != options.field)
      throw FileError(part, "",
                      "holds --field " + done.field + ", not " + options.field + "; remove " +
                          options.out + ".parts to start afresh");
    if (done.input_toml != in.toml_text)
      throw foreign_realization_error(part, options.out, done.input_toml, in.toml_text);
  };
  work.run = [&](int r, const std::string& part, Communicator& group) {
    const Input in = load_input(options.input_file, seeded_overrides(options.overrides, base, r));
    const RealizationRecord record = run_realization(in, options.field, r, group);
    if (group.rank() == 0) write_realization_file(part, record);
    char detail[64];
    std::snprintf(detail, sizeof detail, "speed %.5g m/s", record.summary.speed);
    return RealizationDone{record.summary, detail};
  };
  work.after_realization = options.after_realization;
  work.report = options.report;
  const EnsembleOutcome outcome = run_realizations(work, world);
  if (world.rank() == 0) {
    std::vector<RealizationRecord> all;
    for (int r = 0; r < options.realizations; ++r)
      all.push_back(read_realization_file(realization_path(options.out, r)));
    EnsembleRecord e = average_realizations(all);
    e.granwave_version = GRANWAVE_VERSION;
    e.input_toml = base.toml_text;
    e.mpi_ranks = world.size();
    e.ranks_per_realization = options.ranks_per_realization;
    create_parent_directories(options.out);
    write_ensemble_file(options.out, e);
  }
  return outcome;
}

}  // namespace granwave
