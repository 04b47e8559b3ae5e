// read_run_file: the run file back into memory (tests, analysis, restarts).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "granwave/io/file_error.hpp"
#include "granwave/io/file_kind.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/io/state_validation.hpp"
#include "perf_timing.hpp"
#include "run_file_layout.hpp"

namespace granwave {
namespace {

// A file and the group being read, for FileError.
struct FileContext {
  std::string file;
  std::string group;
};

std::string describe_dims(const std::vector<hsize_t>& dims) {
  std::string text = "[";
  for (std::size_t k = 0; k < dims.size(); ++k) text += (k ? "," : "") + std::to_string(dims[k]);
  return text + "]";
}

bool is_dataset(hid_t parent, const std::string& name) {
  h5::Object object(
      h5::check_id(H5Oopen(parent, name.c_str(), H5P_DEFAULT), parent, "open '" + name + "'"));
  return H5Iget_type(object.get()) == H5I_DATASET;
}

std::size_t dataset_rank(hid_t parent, const std::string& name) {
  h5::Dataset dataset(h5::check_id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), parent,
                                   "open dataset '" + name + "'"));
  return h5::dataset_dims(dataset.get()).size();
}

// The field names of a signals group: the stored order list if there is one (files of this
// writer), else every dataset of the wanted rank found in the group (other writers).
std::vector<std::string> field_names(hid_t group, const char* order_attribute,
                                     std::size_t wanted_rank) {
  if (h5::has_attribute(group, order_attribute)) {
    return io_detail::split_field_names(h5::read_string_attribute(group, order_attribute));
  }
  std::vector<std::string> names;
  for (const std::string& name : h5::link_names(group)) {
    if (name == "time" || name == "layer_z" || name == "layer") continue;
    if (is_dataset(group, name) && dataset_rank(group, name) == wanted_rank) {
      names.push_back(name);
    }
  }
  return names;
}

void read_box_corner(hid_t group, const char* name, double (&corner)[3]) {
  if (!h5::has_attribute(group, name)) return;
  const std::vector<double> values = h5::read_double_array_attribute(group, name);
  if (values.size() != 3) {
    throw std::runtime_error(h5::describe_location(group) + ": attribute '" + name +
                             "' must have 3 values");
  }
  std::copy(values.begin(), values.end(), corner);
}

PackingRecord read_packing(hid_t group) {
  PackingRecord packing;
  packing.id = h5::read_dataset<std::int64_t>(group, "id");
  packing.radius = h5::read_dataset<double>(group, "radius");
  packing.position0 = h5::read_dataset<double>(group, "position0");
  packing.layer = h5::read_dataset<std::int32_t>(group, "layer");
  packing.fixed = h5::read_dataset<std::uint8_t>(group, "fixed");
  // The scalar descriptors are optional so that packing files from other tools load too.
  if (h5::has_attribute(group, "coordination_number")) {
    packing.coordination_number = h5::read_double_attribute(group, "coordination_number");
  }
  if (h5::has_attribute(group, "n_contacts")) {
    packing.n_contacts = h5::read_int64_attribute(group, "n_contacts");
  }
  if (h5::has_attribute(group, "volume_fraction")) {
    packing.volume_fraction = h5::read_double_attribute(group, "volume_fraction");
  }
  if (h5::has_attribute(group, "layer_spacing")) {
    packing.layer_spacing = h5::read_double_attribute(group, "layer_spacing");
  }
  read_box_corner(group, "box_lo", packing.box_lo);
  read_box_corner(group, "box_hi", packing.box_hi);
  return packing;
}

ContactNetworkRecord read_contacts(hid_t group) {
  ContactNetworkRecord contacts;
  contacts.pairs = h5::read_dataset<std::int64_t>(group, "pairs");
  contacts.normal = h5::read_dataset<double>(group, "normal");
  contacts.branch = h5::read_dataset<double>(group, "branch");
  contacts.overlap = h5::read_dataset<double>(group, "overlap");
  contacts.kn = h5::read_dataset<double>(group, "kn");
  contacts.kt = h5::read_dataset<double>(group, "kt");
  return contacts;
}

// A per-layer ([T, L]) or global ([T]) series; its length in rows goes to `rows`.
std::vector<double> read_series(hid_t group, const std::string& name, std::size_t layers,
                                const FileContext& where, std::vector<std::size_t>& rows) {
  const std::string object = where.group + "/" + name;
  if (h5::dataset_type_class(group, name) != H5T_FLOAT)
    throw FileError(where.file, object, "is not a floating-point dataset");
  std::vector<hsize_t> dims;
  std::vector<double> values = h5::read_dataset<double>(group, name, &dims);
  const bool per_layer = layers > 0;
  if (dims.size() != (per_layer ? 2u : 1u) || (per_layer && dims[1] != layers))
    throw FileError(where.file, object,
                    "has shape " + describe_dims(dims) + ", expected " +
                        (per_layer ? "[T, " + std::to_string(layers) + "] (one column per layer_z)"
                                   : std::string("[T]")));
  rows.push_back(dims[0]);
  return values;
}

void check_time_axis(const std::vector<double>& time, const FileContext& where) {
  for (std::size_t k = 0; k < time.size(); ++k) {
    if (!std::isfinite(time[k]))
      throw FileError(where.file, where.group + "/time",
                      "row " + std::to_string(k) + " is not finite");
    if (k > 0 && !(time[k] > time[k - 1]))
      throw FileError(where.file, where.group + "/time",
                      "is not increasing (row " + std::to_string(k) + ")");
  }
}

// Every series has as many rows as /signals/time. A run killed in the middle of a sample
// (complete = 0) may have one more row in the series written first: all are cut to the
// rows every series has.
void match_rows(RunFileContents& c, const std::vector<std::size_t>& rows,
                const FileContext& where) {
  const std::size_t common = *std::min_element(rows.begin(), rows.end());
  const std::size_t most = *std::max_element(rows.begin(), rows.end());
  if (common == most) return;
  if (c.complete)
    throw FileError(where.file, where.group,
                    "the series have different numbers of rows (" + std::to_string(common) +
                        " to " + std::to_string(most) + ") in a file marked complete");
  const std::size_t layers = c.layer_z.size();
  c.time.resize(common);
  for (auto& field : c.layer_data) field.resize(common * layers);
  for (auto& field : c.global_data) field.resize(common);
}

void read_signals(hid_t signals, const std::string& path, RunFileContents& contents) {
  const FileContext where{path, "/signals"};
  std::vector<std::size_t> rows;
  if (h5::has_link(signals, "time")) {
    contents.time = read_series(signals, "time", 0, where, rows);
    check_time_axis(contents.time, where);
  } else {
    rows.push_back(0);
  }
  if (h5::has_link(signals, "layer_z")) {
    contents.layer_z = h5::read_dataset<double>(signals, "layer_z");
    const std::vector<double>& z = contents.layer_z;
    for (std::size_t k = 0; k < z.size(); ++k)
      if (!std::isfinite(z[k]) || (k > 0 && !(z[k] > z[k - 1])))
        throw FileError(path, "/signals/layer_z",
                        "row " + std::to_string(k) + " (" + std::to_string(z[k]) +
                            " m) is not finite or not above the previous layer");
  }
  contents.layer_fields = field_names(signals, "layer_fields", 2);
  for (const std::string& name : contents.layer_fields) {
    contents.layer_data.push_back(read_series(signals, name, contents.layer_z.size(), where, rows));
  }
  if (h5::has_link(signals, "global")) {
    h5::Group global = h5::open_group(signals, "global");
    contents.global_fields =
        h5::has_attribute(signals, "global_fields")
            ? io_detail::split_field_names(h5::read_string_attribute(signals, "global_fields"))
            : field_names(global.get(), "global_fields", 1);
    const FileContext global_where{path, "/signals/global"};
    for (const std::string& name : contents.global_fields) {
      contents.global_data.push_back(read_series(global.get(), name, 0, global_where, rows));
    }
  }
  match_rows(contents, rows, where);
}

void require_length(std::size_t actual, std::size_t expected, const FileContext& where,
                    const std::string& name, const std::string& rows) {
  if (actual != expected)
    throw FileError(where.file, where.group + "/" + name,
                    "holds " + std::to_string(actual) + " values, expected " +
                        std::to_string(expected) + " (" + rows + ")");
}

// /packing and /packing/contacts agree in length, every layer is one of the bar's and every
// contact names two particles of /packing/id.
void check_packing(const RunFileContents& c, const std::string& path) {
  const FileContext where{path, "/packing"};
  const PackingRecord& p = c.packing;
  const std::size_t n = p.id.size();
  const std::string per_particle = std::to_string(n) + " particles in /packing/id";
  require_length(p.radius.size(), n, where, "radius", per_particle);
  require_length(p.layer.size(), n, where, "layer", per_particle);
  require_length(p.fixed.size(), n, where, "fixed", per_particle);
  require_length(p.position0.size(), 3 * n, where, "position0", per_particle + ", 3 each");
  for (std::size_t k = 0; k < n; ++k) {
    if (!(std::isfinite(p.radius[k]) && p.radius[k] > 0.0))
      throw FileError(path, "/packing/radius",
                      "row " + std::to_string(k) + " is not a positive radius");
    const bool known_layer =
        p.layer[k] >= 0 &&
        (c.layer_z.empty() || static_cast<std::size_t>(p.layer[k]) < c.layer_z.size());
    if (!known_layer)
      throw FileError(path, "/packing/layer",
                      "row " + std::to_string(k) + " holds layer " + std::to_string(p.layer[k]) +
                          ", which /signals/layer_z does not have");
  }
  const ContactNetworkRecord& e = c.contacts;
  const std::size_t contacts = e.kn.size();
  const FileContext network{path, "/packing/contacts"};
  const std::string per_contact = std::to_string(contacts) + " contacts in kn";
  require_length(e.pairs.size(), 2 * contacts, network, "pairs", per_contact + ", 2 each");
  require_length(e.normal.size(), 3 * contacts, network, "normal", per_contact + ", 3 each");
  require_length(e.branch.size(), 3 * contacts, network, "branch", per_contact + ", 3 each");
  require_length(e.overlap.size(), contacts, network, "overlap", per_contact);
  require_length(e.kt.size(), contacts, network, "kt", per_contact);
  pair_indices(p.id, e.pairs, {path, "/packing"});
}

PerfRecord read_perf(hid_t group) {
  PerfRecord perf;
  perf.steps = h5::read_int64_attribute(group, "steps");
  perf.particles = h5::read_int64_attribute(group, "particles");
  perf.wall_seconds = h5::read_double_attribute(group, "wall_seconds");
  perf.particle_steps_per_second = h5::read_double_attribute(group, "particle_steps_per_second");
  if (h5::has_attribute(group, "simd_target"))
    perf.simd_target = h5::read_string_attribute(group, "simd_target");
  if (h5::has_link(group, "timing")) perf.timing = read_perf_timing(group);
  if (h5::has_link(group, "communication")) perf.communication = read_perf_communication(group);
  return perf;
}

}  // namespace

static RunFileContents read_run_file_unguarded(const std::string& path) {
  const h5::ScopedErrorSilence silence;
  h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
  const hid_t root = file.get();
  require_file_kind(root, path, file_kind::run, "the run-file reader");

  RunFileContents contents;
  contents.complete = h5::read_int64_attribute(root, "complete") != 0;
  contents.granwave_version = h5::read_string_attribute(root, "granwave_version");
  contents.input_toml = h5::read_string_attribute(root, "input");
  contents.mpi_ranks = static_cast<int>(h5::read_int64_attribute(root, "mpi_ranks"));

  // Everything below is optional: a run that crashed early may not have written it yet.
  if (h5::has_link(root, "packing")) {
    h5::Group packing = h5::open_group(root, "packing");
    if (h5::has_link(packing.get(), "id")) contents.packing = read_packing(packing.get());
    if (h5::has_link(packing.get(), "contacts")) {
      h5::Group contacts = h5::open_group(packing.get(), "contacts");
      contents.contacts = read_contacts(contacts.get());
    }
  }
  if (h5::has_link(root, "signals")) {
    h5::Group signals = h5::open_group(root, "signals");
    read_signals(signals.get(), path, contents);
  }
  check_packing(contents, path);
  if (h5::has_link(root, "perf")) {
    h5::Group perf = h5::open_group(root, "perf");
    contents.perf = read_perf(perf.get());
  }
  if (h5::has_link(root, "snapshots")) {
    h5::Group snapshots = h5::open_group(root, "snapshots");
    contents.n_snapshots = static_cast<int>(h5::link_names(snapshots.get()).size());
  }
  return contents;
}

RunFileContents read_run_file(const std::string& path) {
  return read_or_refuse(path, [&] { return read_run_file_unguarded(path); });
}

}  // namespace granwave
