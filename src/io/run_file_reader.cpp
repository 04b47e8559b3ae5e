// read_run_file: the run file back into memory (tests, analysis, restarts).
#include <algorithm>
#include <stdexcept>

#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/run_file.hpp"
#include "perf_timing.hpp"
#include "run_file_layout.hpp"

namespace granwave {
namespace {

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
    if (name == "time" || name == "layer_z") continue;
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

void read_signals(hid_t signals, RunFileContents& contents) {
  if (h5::has_link(signals, "time")) contents.time = h5::read_dataset<double>(signals, "time");
  if (h5::has_link(signals, "layer_z")) {
    contents.layer_z = h5::read_dataset<double>(signals, "layer_z");
  }
  contents.layer_fields = field_names(signals, "layer_fields", 2);
  for (const std::string& name : contents.layer_fields) {
    contents.layer_data.push_back(h5::read_dataset<double>(signals, name));
  }
  if (!h5::has_link(signals, "global")) return;
  h5::Group global = h5::open_group(signals, "global");
  contents.global_fields =
      h5::has_attribute(signals, "global_fields")
          ? io_detail::split_field_names(h5::read_string_attribute(signals, "global_fields"))
          : field_names(global.get(), "global_fields", 1);
  for (const std::string& name : contents.global_fields) {
    contents.global_data.push_back(h5::read_dataset<double>(global.get(), name));
  }
}

PerfRecord read_perf(hid_t group) {
  PerfRecord perf;
  perf.steps = h5::read_int64_attribute(group, "steps");
  perf.particles = h5::read_int64_attribute(group, "particles");
  perf.wall_seconds = h5::read_double_attribute(group, "wall_seconds");
  perf.particle_steps_per_second = h5::read_double_attribute(group, "particle_steps_per_second");
  if (h5::has_link(group, "timing")) perf.timing = read_perf_timing(group);
  return perf;
}

}  // namespace

RunFileContents read_run_file(const std::string& path) {
  const h5::ScopedErrorSilence silence;
  h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
  const hid_t root = file.get();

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
    read_signals(signals.get(), contents);
  }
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

}  // namespace granwave
