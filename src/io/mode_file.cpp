// Mode realization and mode ensemble files (see granwave/io/mode_file.hpp).
#include "granwave/io/mode_file.hpp"

#include <cstdio>
#include <span>
#include <stdexcept>

#include "double_datasets.hpp"
#include "granwave/io/file_error.hpp"
#include "granwave/io/file_kind.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/staged_file.hpp"
#include "realization_summaries.hpp"
#include "relax_attributes.hpp"

namespace granwave {
namespace {

using io_detail::get;
using io_detail::put;

void put_ints(hid_t g, const char* name, const std::vector<int>& v) {
  const std::vector<std::int64_t> wide(v.begin(), v.end());
  h5::write_dataset<std::int64_t>(g, name, std::span<const std::int64_t>(wide), {wide.size()});
}

std::string set_name(std::size_t s) {
  char name[32];
  std::snprintf(name, sizeof name, "set_%02zu", s);
  return name;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out += ',';  // appended apart: GCC 12 -Wrestrict false positive
    out += n;
  }
  return out;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    out.push_back(
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// "8+10" for the set {8, 10}.
std::string label(const std::vector<int>& inserted) {
  std::string out;
  for (int kappa : inserted) {
    if (!out.empty()) out += '+';
    out += std::to_string(kappa);
  }
  return out;
}

void write_rates(hid_t g, const ModeRates& r, hsize_t bands) {
  h5::write_double_attribute(g, "decay", r.decay);
  h5::write_double_attribute(g, "decay_stderr", r.decay_stderr);
  h5::write_double_attribute(g, "decay_unscaled", r.decay_unscaled);
  h5::write_double_attribute(g, "decay_unscaled_stderr", r.decay_unscaled_stderr);
  h5::write_double_attribute(g, "sum_into", r.sum_into);
  h5::write_double_attribute(g, "c_i", r.c_i);
  h5::write_double_attribute(g, "c_i_stderr", r.c_i_stderr);
  h5::write_int64_attribute(g, "samples", r.samples);
  put(g, "into", r.into, {bands});
  put(g, "into_stderr", r.into_stderr, {bands});
}

// One column per realization of a per-realization rate.
void write_rate_columns(hid_t g, const std::vector<ModeRates>& all, hsize_t bands) {
  auto column = [&](const char* name, double ModeRates::*member) {
    std::vector<double> v;
    for (const ModeRates& r : all) v.push_back(r.*member);
    put(g, name, v);
  };
  column("decay", &ModeRates::decay);
  column("decay_stderr", &ModeRates::decay_stderr);
  column("decay_unscaled", &ModeRates::decay_unscaled);
  column("sum_into", &ModeRates::sum_into);
  column("c_i", &ModeRates::c_i);
  column("c_i_stderr", &ModeRates::c_i_stderr);
  std::vector<double> into;
  for (const ModeRates& r : all) into.insert(into.end(), r.into.begin(), r.into.end());
  put(g, "into", into, {all.size(), bands});
}

}  // namespace

void write_mode_realization_file(const std::string& path, const ModeRealizationRecord& r) {
  const hsize_t e = r.early_time.size(), t = r.time.size(), b = r.bands, f = t / 2 + 1;
  write_staged_file(path, [&](hid_t root) {
    write_file_kind(root, file_kind::mode_realization);
    h5::write_string_attribute(root, "input", r.input_toml);
    h5::write_string_attribute(root, "fields", joined(r.fields));
    h5::write_int64_attribute(root, "index", r.summary.index);
    h5::write_int64_attribute(root, "seed", r.summary.seed);
    h5::write_int_attribute(root, "layers", r.layers);
    h5::write_int_attribute(root, "bands", r.bands);
    h5::write_int_attribute(root, "sets", static_cast<int>(r.sets.size()));
    h5::write_double_attribute(root, "dt", r.dt);
    h5::write_double_attribute(root, "interval", r.interval);
    h5::write_double_attribute(root, "layer_spacing", r.layer_spacing);
    h5::write_double_attribute(root, "length", r.length);
    {
      const h5::Group relax = h5::open_or_create_group(root, "relax");
      write_relax_attributes(relax.get(), r.summary.relax);
    }
    put(root, "early_time", r.early_time);
    put(root, "time", r.time);
    for (std::size_t s = 0; s < r.sets.size(); ++s) {
      const ModeSetRun& run = r.sets[s];
      const h5::Group set = h5::open_or_create_group(root, set_name(s));
      put_ints(set.get(), "inserted", run.inserted);
      put(set.get(), "clapping", run.clapping, {t});
      const hsize_t n = run.inserted.size();
      for (std::size_t k = 0; k < r.fields.size(); ++k) {
        const ModeFieldSpectra& x = run.fields.at(k);
        const h5::Group g = h5::open_or_create_group(set.get(), r.fields[k]);
        put(g.get(), "early_amplitude", x.early_amplitude, {e, b});
        put(g.get(), "amplitude", x.amplitude, {t, b});
        put(g.get(), "image", x.image, {f, b});
        put(g.get(), "inserted_amplitude", x.inserted_amplitude, {t, n});
        put(g.get(), "inserted_frequency", x.inserted_frequency, {n});
      }
    }
  });
}

static ModeRealizationRecord read_mode_realization_file_unguarded(const std::string& path) {
  const h5::ScopedErrorSilence silence;
  const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
  const hid_t root = file.get();
  require_file_kind(root, path, file_kind::mode_realization, "`granwave modes`");
  ModeRealizationRecord r;
  r.input_toml = h5::read_string_attribute(root, "input");
  r.fields = split(h5::read_string_attribute(root, "fields"));
  r.summary.index = h5::read_int64_attribute(root, "index");
  r.summary.seed = h5::read_int64_attribute(root, "seed");
  r.layers = static_cast<int>(h5::read_int64_attribute(root, "layers"));
  r.bands = static_cast<int>(h5::read_int64_attribute(root, "bands"));
  r.dt = h5::read_double_attribute(root, "dt");
  r.interval = h5::read_double_attribute(root, "interval");
  r.layer_spacing = h5::read_double_attribute(root, "layer_spacing");
  r.length = h5::read_double_attribute(root, "length");
  {
    const h5::Group relax = h5::open_group(root, "relax");
    r.summary.relax = read_relax_attributes(relax.get());
  }
  r.early_time = h5::read_dataset<double>(root, "early_time");
  r.time = h5::read_dataset<double>(root, "time");
  const hsize_t e = r.early_time.size(), t = r.time.size(), b = r.bands, f = t / 2 + 1;
  const std::int64_t sets = h5::read_int64_attribute(root, "sets");
  for (std::int64_t s = 0; s < sets; ++s) {
    const std::string name = set_name(static_cast<std::size_t>(s));
    const h5::Group set = h5::open_group(root, name);
    ModeSetRun& run = r.sets.emplace_back();
    for (std::int64_t kappa : h5::read_dataset<std::int64_t>(set.get(), "inserted"))
      run.inserted.push_back(static_cast<int>(kappa));
    run.clapping = get(set.get(), "clapping", {t}, path + "/" + name);
    const hsize_t n = run.inserted.size();
    for (const std::string& field : r.fields) {
      const h5::Group g = h5::open_group(set.get(), field);
      const std::string where = path + "/" + name + "/" + field;
      ModeFieldSpectra& x = run.fields.emplace_back();
      x.early_amplitude = get(g.get(), "early_amplitude", {e, b}, where);
      x.amplitude = get(g.get(), "amplitude", {t, b}, where);
      x.image = get(g.get(), "image", {f, b}, where);
      x.inserted_amplitude = get(g.get(), "inserted_amplitude", {t, n}, where);
      x.inserted_frequency = get(g.get(), "inserted_frequency", {n}, where);
    }
  }
  return r;
}

ModeRealizationRecord read_mode_realization_file(const std::string& path) {
  return read_or_refuse(path, [&] { return read_mode_realization_file_unguarded(path); });
}

namespace {

// One mode set's averages: /modes/set_NNN with a group per field and its rates.
void write_set_average(hid_t modes, std::size_t index, const ModeEnsembleRecord& m) {
  const hsize_t e = m.early_time.size(), t = m.time.size(), b = m.bands, f = m.frequency.size();
  const ModeSetAverage& a = m.sets[index];
  const h5::Group set = h5::open_or_create_group(modes, set_name(index));
  put_ints(set.get(), "inserted", a.inserted);
  h5::write_string_attribute(set.get(), "label", label(a.inserted));
  put(set.get(), "clapping_mean", a.clapping_mean, {t});
  put(set.get(), "clapping_stderr", a.clapping_stderr, {t});
  const hsize_t n = a.inserted.size();
  for (std::size_t k = 0; k < m.fields.size(); ++k) {
    const ModeFieldAverage& x = a.fields.at(k);
    const h5::Group field = h5::open_or_create_group(set.get(), m.fields[k]);
    const hid_t fg = field.get();
    put(fg, "early_amplitude_mean", x.early_amplitude_mean, {e, b});
    put(fg, "early_amplitude_stderr", x.early_amplitude_stderr, {e, b});
    put(fg, "early_scaled", x.early_scaled, {e, b});
    put(fg, "amplitude_mean", x.amplitude_mean, {t, b});
    put(fg, "amplitude_stderr", x.amplitude_stderr, {t, b});
    put(fg, "scaled", x.scaled, {t, b});
    put(fg, "image_mean", x.image_mean, {f, b});
    put(fg, "image_stderr", x.image_stderr, {f, b});
    put(fg, "inserted_amplitude_mean", x.inserted_amplitude_mean, {t, n});
    put(fg, "inserted_amplitude_stderr", x.inserted_amplitude_stderr, {t, n});
    put(fg, "inserted_frequency_mean", x.inserted_frequency_mean, {n});
    put(fg, "inserted_frequency_stderr", x.inserted_frequency_stderr, {n});
  }
  if (!a.has_rates) return;
  const h5::Group rates = h5::open_or_create_group(set.get(), "rates");
  write_rates(rates.get(), a.rates, b);
  const h5::Group per = h5::open_or_create_group(rates.get(), "per_realization");
  write_rate_columns(per.get(), a.rates_per_realization, b);
}

void write_linear_growth(hid_t modes, const LinearGrowthRecord& lg) {
  const h5::Group growth = h5::open_or_create_group(modes, "linear_growth");
  const hid_t g = growth.get();
  put_ints(g, "inserted", lg.inserted);
  put(g, "c_i", lg.c_i);
  put(g, "c_i_stderr", lg.c_i_stderr);
  h5::write_double_attribute(g, "c_hat", lg.c_hat);
  h5::write_double_attribute(g, "c_hat_stderr", lg.c_hat_stderr);
  put(g, "c_hat_per_realization", lg.c_hat_per_realization);
  put(g, "c_hat_stderr_per_realization", lg.c_hat_stderr_per_realization);
}

}  // namespace

void write_mode_ensemble_file(const std::string& path, const ModeEnsembleRecord& m) {
  const hsize_t b = m.bands, f = m.frequency.size();
  write_staged_file(path, [&](hid_t root) {
    write_file_kind(root, file_kind::modes);
    h5::write_string_attribute(root, "granwave_version", m.granwave_version);
    h5::write_string_attribute(root, "input", m.input_toml);
    h5::write_int_attribute(root, "mpi_ranks", m.mpi_ranks);
    h5::write_int_attribute(root, "ranks_per_realization", m.ranks_per_realization);
    h5::write_int_attribute(root, "realizations", static_cast<int>(m.realizations.size()));
    const h5::Group modes = h5::open_or_create_group(root, "modes");
    const hid_t g = modes.get();
    h5::write_string_attribute(g, "fields", joined(m.fields));
    h5::write_int_attribute(g, "layers", m.layers);
    h5::write_int_attribute(g, "bands", m.bands);
    h5::write_int_attribute(g, "early_steps", m.early_steps);
    h5::write_int_attribute(g, "fit_first", m.fit_first);
    h5::write_int_attribute(g, "fit_last", m.fit_last);
    h5::write_int_attribute(g, "sets", static_cast<int>(m.sets.size()));
    h5::write_double_attribute(g, "dt", m.dt);
    h5::write_double_attribute(g, "interval", m.interval);
    h5::write_double_attribute(g, "layer_spacing", m.layer_spacing);
    h5::write_double_attribute(g, "length", m.length);
    put(g, "early_time", m.early_time);
    put(g, "time", m.time);
    put(g, "frequency", m.frequency);
    std::vector<double> kappa(b), wavelength(b);
    for (hsize_t k = 0; k < b; ++k) {
      kappa[k] = double(k + 1);
      wavelength[k] = double(m.layers) / double(k + 1);
    }
    put(g, "mode_number", kappa);
    put(g, "wavelength", wavelength);
    put(g, "lattice_frequency", m.lattice_frequency, {b});
    write_realization_summaries(g, m.realizations, false);
    for (std::size_t s = 0; s < m.sets.size(); ++s) write_set_average(g, s, m);
    const h5::Group sup = h5::open_or_create_group(g, "superposition");
    for (std::size_t k = 0; k < m.superposition.size(); ++k) {
      const h5::Group field = h5::open_or_create_group(sup.get(), m.fields.at(k));
      put(field.get(), "image", m.superposition[k], {f, b});
    }
    if (m.has_linear_growth) write_linear_growth(g, m.linear_growth);
    h5::write_int_attribute(root, "complete", 1);
  });
}

}  // namespace granwave
