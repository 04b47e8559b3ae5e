// Realization and ensemble files (see granwave/io/ensemble_file.hpp).
#include "granwave/io/ensemble_file.hpp"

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

}  // namespace

void write_realization_file(const std::string& path, const RealizationRecord& r) {
  const hsize_t t = r.samples, l = r.layers, f = r.samples / 2 + 1;
  write_staged_file(path, [&](hid_t root) {
    write_file_kind(root, file_kind::realization);
    h5::write_string_attribute(root, "input", r.input_toml);
    h5::write_string_attribute(root, "field", r.field);
    h5::write_int64_attribute(root, "index", r.summary.index);
    h5::write_int64_attribute(root, "seed", r.summary.seed);
    h5::write_double_attribute(root, "speed", r.summary.speed);
    h5::write_double_attribute(root, "final_clapping", r.summary.clapping);
    h5::write_double_attribute(root, "interval", r.interval);
    h5::write_double_attribute(root, "layer_spacing", r.layer_spacing);
    {
      const h5::Group relax = h5::open_or_create_group(root, "relax");
      write_relax_attributes(relax.get(), r.summary.relax);
    }
    put(root, "time", r.time);
    put(root, "layer_z", r.layer_z);
    put(root, "signal", r.signal, {t, l});
    put(root, "clapping", r.clapping);
    put(root, "spectrum", r.spectrum, {f, l});
    put(root, "dispersion", r.dispersion, {f, l});
  });
}

static RealizationRecord read_realization_file_unguarded(const std::string& path) {
  const h5::ScopedErrorSilence silence;
  const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
  const hid_t root = file.get();
  require_file_kind(root, path, file_kind::realization, "`granwave ensemble`");
  RealizationRecord r;
  r.input_toml = h5::read_string_attribute(root, "input");
  r.field = h5::read_string_attribute(root, "field");
  r.summary.index = h5::read_int64_attribute(root, "index");
  r.summary.seed = h5::read_int64_attribute(root, "seed");
  r.summary.speed = h5::read_double_attribute(root, "speed");
  r.summary.clapping = h5::read_double_attribute(root, "final_clapping");
  r.interval = h5::read_double_attribute(root, "interval");
  r.layer_spacing = h5::read_double_attribute(root, "layer_spacing");
  {
    const h5::Group relax = h5::open_group(root, "relax");
    r.summary.relax = read_relax_attributes(relax.get());
  }
  r.time = h5::read_dataset<double>(root, "time");
  r.layer_z = h5::read_dataset<double>(root, "layer_z");
  r.samples = static_cast<int>(r.time.size());
  r.layers = static_cast<int>(r.layer_z.size());
  const hsize_t t = r.samples, l = r.layers, f = r.samples / 2 + 1;
  r.signal = get(root, "signal", {t, l}, path);
  r.clapping = get(root, "clapping", {t}, path);
  r.spectrum = get(root, "spectrum", {f, l}, path);
  r.dispersion = get(root, "dispersion", {f, l}, path);
  return r;
}

RealizationRecord read_realization_file(const std::string& path) {
  return read_or_refuse(path, [&] { return read_realization_file_unguarded(path); });
}

void write_ensemble_file(const std::string& path, const EnsembleRecord& e) {
  const hsize_t t = e.samples, l = e.layers, f = e.samples / 2 + 1;
  write_staged_file(path, [&](hid_t root) {
    write_file_kind(root, file_kind::ensemble);
    h5::write_string_attribute(root, "granwave_version", e.granwave_version);
    h5::write_string_attribute(root, "input", e.input_toml);
    h5::write_string_attribute(root, "field", e.field);
    h5::write_int_attribute(root, "mpi_ranks", e.mpi_ranks);
    h5::write_int_attribute(root, "ranks_per_realization", e.ranks_per_realization);
    h5::write_int_attribute(root, "realizations", static_cast<int>(e.realizations.size()));
    const h5::Group group = h5::open_or_create_group(root, "ensemble");
    const hid_t g = group.get();
    put(g, "time", e.time);
    put(g, "layer_z", e.layer_z);
    put(g, "frequency", e.frequency);
    put(g, "wavenumber", e.wavenumber);
    put(g, "signal_mean", e.signal_mean, {t, l});
    put(g, "signal_stderr", e.signal_stderr, {t, l});
    put(g, "clapping_mean", e.clapping_mean);
    put(g, "clapping_stderr", e.clapping_stderr);
    put(g, "spectrum_mean", e.spectrum_mean, {f, l});
    put(g, "spectrum_stderr", e.spectrum_stderr, {f, l});
    put(g, "dispersion_mean", e.dispersion_mean, {f, l});
    put(g, "dispersion_stderr", e.dispersion_stderr, {f, l});
    write_realization_summaries(g, e.realizations, true);
    h5::write_int_attribute(root, "complete", 1);
  });
}

}  // namespace granwave
