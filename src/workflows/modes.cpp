// `granwave modes`: each packing relaxed once, every mode set inserted into it as a
// standing wave and recorded (see granwave/workflows/modes.hpp).
#include "granwave/workflows/modes.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <span>

#include "granwave/analysis/mode_spectra.hpp"
#include "granwave/build_info.hpp"
#include "granwave/config/input.hpp"
#include "granwave/core/message_text.hpp"
#include "granwave/io/packing_file.hpp"
#include "granwave/simulation/setup.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

namespace {

std::vector<int> field_indices(const Input& in) {
  const std::vector<std::string>& names = layer_field_names();
  std::vector<int> indices;
  for (const std::string& field : in.modes.fields) {
    const auto it = std::find(names.begin(), names.end(), field);
    if (it == names.end())
      throw in.error("modes.fields", "'" + field + "' is not a layer signal (u_z, v_z, epot, ...)");
    indices.push_back(static_cast<int>(it - names.begin()));
  }
  return indices;
}

std::string packing_path(const std::string& out, int index) {
  char name[64];
  std::snprintf(name, sizeof name, "packing_%05d.h5", index);
  return (std::filesystem::path(out + ".parts") / name).string();
}

std::string mode_list(const std::vector<int>& modes) {
  std::string text = "[";
  for (std::size_t i = 0; i < modes.size(); ++i) text += (i ? "," : "") + std::to_string(modes[i]);
  return text + "]";
}

// The layer signals of one run: every step up to early_steps, then every output.interval.
struct SetSignals {
  std::vector<std::vector<double>> early, late;  // per field, [E, L] and [T, L]
  std::vector<double> early_time, time, clapping;
  RelaxRecord relax;  // how the packing came to rest, with C and E_pot at excitation
  int layers = 0;
  double dt = 0.0, interval = 0.0, layer_spacing = 0.0, length = 0.0;
};

// Before any relaxation: the early samples must lie within the run.
void check_early_steps(const Input& in) {
  const Packing packing = build_packing(in);
  const ParticleStore& p = packing.particles;
  const double lightest = p.size() ? *std::min_element(p.mass.begin(), p.mass.end()) : 1.0;
  const long steps = choose_time_step(in, lightest).steps;
  if (in.modes.early_steps > steps)
    throw in.error("modes.early_steps",
                   "must be <= the run's " + count_text(steps, "step") + " (run.duration / dt)");
}

SetSignals record_set(const Input& in, const std::vector<int>& fields, Communicator& group) {
  Simulation sim(in, group);
  const TimeStepChoice& ts = sim.time_step();
  SetSignals out;
  out.relax = sim.prepare();
  const int layers = out.layers = sim.packing().n_layers;
  out.dt = ts.dt;
  out.interval = ts.dt * ts.steps_per_sample;
  out.layer_spacing = sim.packing().layer_spacing;
  out.length = sim.packing().box.length(2);
  out.early.resize(fields.size());
  out.late.resize(fields.size());
  auto keep = [&](const Sample& s, std::vector<std::vector<double>>& into) {
    if (group.rank() != 0) return;  // the spectra are computed there
    for (std::size_t f = 0; f < fields.size(); ++f)
      for (int l = 0; l < layers; ++l) into[f].push_back(s.layer(fields[f], l));
  };
  const Sample first = sim.sample_on_root();
  if (out.relax.method == "none") {  // e.g. the regular bar: its state at excitation
    out.relax.coordination_number = first.global(kCoordination);
    out.relax.n_contacts = static_cast<std::int64_t>(first.global(kContacts));
    out.relax.epot = first.global(kGlobalEpot);
  }
  keep(first, out.early);
  keep(first, out.late);
  out.early_time.push_back(sim.time());
  out.time.push_back(sim.time());
  out.clapping.push_back(first.global(kClapping));
  const auto is_early = [&](long step) { return step <= in.modes.early_steps; };
  const auto is_late = [&](long step) { return step % ts.steps_per_sample == 0; };
  sim.advance(1, ts.steps,
              {[&](long step) { return is_early(step) || is_late(step); },
               [&](long step, bool recorded) {
                 if (!recorded) return true;
                 const Sample& s = sim.sample_on_root();
                 if (is_early(step)) {
                   keep(s, out.early);
                   out.early_time.push_back(sim.time());
                 }
                 if (is_late(step)) {
                   keep(s, out.late);
                   out.time.push_back(sim.time());
                   out.clapping.push_back(s.global(kClapping));
                 }
                 return true;
               }});
  return out;
}

ModeFieldSpectra field_spectra(const std::vector<double>& early, const std::vector<double>& late,
                               int early_samples, int samples, int layers, double interval,
                               const std::vector<int>& inserted, const std::vector<double>& time) {
  using namespace analysis;
  ModeFieldSpectra x;
  x.early_amplitude = mode_amplitudes(early, early_samples, layers);
  x.amplitude = mode_amplitudes(late, samples, layers);
  x.image = mode_frequency_image(late, samples, layers, interval);
  const auto c = mode_coefficients(late, samples, layers);
  const std::size_t n = inserted.size();
  x.inserted_amplitude.assign(static_cast<std::size_t>(samples) * n, kNoValue);
  x.inserted_frequency.assign(n, kNoValue);
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<double> p = in_phase_amplitude(c, samples, mode_bands(layers), inserted[i]);
    if (p.empty()) continue;  // the field does not carry this mode (e.g. w_z)
    for (int t = 0; t < samples; ++t) x.inserted_amplitude[t * n + i] = p[t];
    x.inserted_frequency[i] = oscillation_frequency(time, p);
  }
  return x;
}

}  // namespace

std::vector<std::vector<int>> mode_sets(const Input& input) {
  if (!input.modes.sets.empty()) return input.modes.sets;
  return {input.source.modes};
}

namespace {

// Relaxes (if asked) and runs every mode set from one packing; complete on group rank 0.
ModeRealizationRecord run_mode_realization(const ModesOptions& options,
                                           const std::vector<std::string>& overrides, int index,
                                           Communicator& group) {
  const Input in = load_input(options.input_file, overrides);
  const std::vector<int> fields = field_indices(in);
  ModeRealizationRecord r;
  r.input_toml = in.toml_text;
  r.fields = in.modes.fields;
  r.summary.index = index;
  r.summary.seed = static_cast<std::int64_t>(in.packing.polydispersity.seed);
  std::vector<std::string> packing_overrides;
  if (in.relax.enabled) {
    const std::string packing = packing_path(options.out, index);
    // Relaxed once per packing; a packing file left by a killed job is reused. Whether it
    // is there is what the group's rank 0 sees, so that the group relaxes (collectively)
    // or not as one.
    bool have = false;
    if (group.rank() == 0 && std::filesystem::exists(packing))
      have = read_packing_file(packing).input_toml == in.toml_text;
    if (!decided_by_root(group, have)) {
      Simulation sim(in, group);
      sim.relax();
      const PackingFileRecord state = sim.packing_file_record();
      if (group.rank() == 0) write_packing_file(packing, state);
      std::int64_t barrier = 0;  // the file is whole before the group reads it
      group.sum_all(std::span<std::int64_t>(&barrier, 1));
    }
    packing_overrides = {"packing.type=\"file\"", "packing.path=" + toml_string(packing),
                         "relax.enabled=false"};
  }
  for (const std::vector<int>& set : mode_sets(in)) {
    std::vector<std::string> set_overrides = overrides;
    set_overrides.push_back("source.modes=" + mode_list(set));
    set_overrides.insert(set_overrides.end(), packing_overrides.begin(), packing_overrides.end());
    const SetSignals s = record_set(load_input(options.input_file, set_overrides), fields, group);
    if (r.sets.empty()) {
      r.summary.relax = s.relax;
      r.layers = s.layers;
      r.bands = analysis::mode_bands(r.layers);
      r.dt = s.dt;
      r.interval = s.interval;
      r.layer_spacing = s.layer_spacing;
      r.length = s.length;
    }
    ModeSetRun& run = r.sets.emplace_back();
    run.inserted = set;
    run.clapping = s.clapping;
    r.early_time = s.early_time;
    r.time = s.time;
    if (group.rank() != 0) continue;
    const int early = static_cast<int>(s.early_time.size()), late = static_cast<int>(s.time.size());
    for (std::size_t f = 0; f < fields.size(); ++f)
      run.fields.push_back(
          field_spectra(s.early[f], s.late[f], early, late, r.layers, r.interval, set, s.time));
  }
  return r;
}

}  // namespace

ModesOutcome run_modes(const ModesOptions& options, Communicator& world) {
  const Input base = load_input(options.input_file, options.overrides);
  if (base.source.type != "standing_wave")
    throw base.error("source.type",
                     "granwave modes inserts standing waves: set source.type = "
                     "\"standing_wave\" (its amplitude is used for every set)");
  field_indices(base);
  check_early_steps(base);
  const bool seeded = base.packing.polydispersity.enabled && base.packing.type == "fcc";
  if (!seeded && options.realizations > 1)
    throw base.error("packing.polydispersity",
                     "realizations differ only in packing.polydispersity.seed: without "
                     "[packing.polydispersity] (and packing.type = \"fcc\") run one");
  // A realization's input, as stored in its file and compared on resume, has a neutral
  // fit window: the fits are made on the averages only, so the window may change between
  // runs of the job without redoing the packings.
  auto overrides_of = [&](int r) {
    std::vector<std::string> o =
        seeded ? seeded_overrides(options.overrides, base, r) : options.overrides;
    o.insert(o.end(), {"modes.fit_first=0", "modes.fit_last=1"});
    return o;
  };
  RealizationWork work;
  work.count = options.realizations;
  work.ranks_per_realization = options.ranks_per_realization;
  work.out = options.out;
  work.check_done = [&](int r, const std::string& part) {
    const Input in = load_input(options.input_file, overrides_of(r));
    const std::string stored = read_mode_realization_file(part).input_toml;
    if (stored != in.toml_text)
      throw foreign_realization_error(part, options.out, stored, in.toml_text);
  };
  work.run = [&](int r, const std::string& part, Communicator& group) {
    const ModeRealizationRecord record = run_mode_realization(options, overrides_of(r), r, group);
    if (group.rank() == 0) write_mode_realization_file(part, record);
    return RealizationDone{record.summary, std::to_string(record.sets.size()) + " sets"};
  };
  work.after_realization = options.after_realization;
  work.report = options.report;
  ModesOutcome outcome;
  outcome.realizations = run_realizations(work, world);
  if (world.rank() != 0) return outcome;
  std::vector<ModeRealizationRecord> all;
  for (int r = 0; r < options.realizations; ++r)
    all.push_back(read_mode_realization_file(realization_path(options.out, r)));
  ModeEnsembleRecord& m = outcome.record;
  m = average_mode_realizations(all, base);
  fit_mode_rates(m, all);
  outcome.c_hat_estimates = c_hat_estimates(m, all);
  m.granwave_version = GRANWAVE_VERSION;
  m.input_toml = base.toml_text;
  m.mpi_ranks = world.size();
  m.ranks_per_realization = options.ranks_per_realization;
  create_parent_directories(options.out);
  write_mode_ensemble_file(options.out, m);
  return outcome;
}

}  // namespace granwave
