// /checkpoint of the run file (see granwave/io/checkpoint.hpp).
#include "granwave/io/checkpoint.hpp"

#include <functional>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "granwave/io/file_error.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/state_validation.hpp"
#include "state_arrays.hpp"

namespace granwave {
namespace {

constexpr const char* kGroup = "checkpoint";
constexpr const char* kStaging = "checkpoint_new";
// Raised whenever the layout changes incompatibly, so that an old binary refuses a newer
// checkpoint instead of misreading it.
constexpr int kFormatVersion = 1;

hsize_t first_dim(hid_t group, const char* name) {
  h5::Dataset dataset(h5::check_id(H5Dopen2(group, name, H5P_DEFAULT), group,
                                   std::string("open dataset '") + name + "'"));
  const std::vector<hsize_t> dims = h5::dataset_dims(dataset.get());
  return dims.empty() ? 0 : dims[0];
}

void check_record(const std::string& file, const CheckpointRecord& record) {
  if (record.history_size < 0) {
    throw std::invalid_argument(file + ": checkpoint history_size " +
                                std::to_string(record.history_size) + " is negative");
  }
  const hsize_t particles = record.id.size();
  const hsize_t entries = record.owner_id.size();
  for_each_array(record, [&](const char* name, const auto& values, const Shape& shape) {
    const std::vector<hsize_t> dims = dims_of(shape, particles, entries);
    const hsize_t expected = dims.size() == 2 ? dims[0] * dims[1] : dims[0];
    if (values.size() != expected) {
      throw std::invalid_argument(file + ": checkpoint array '" + name + "' has " +
                                  std::to_string(values.size()) + " values, expected " +
                                  std::to_string(expected) + " for " + std::to_string(particles) +
                                  " particles and " + std::to_string(entries) + " contact entries");
    }
  });
}

void delete_link(hid_t file, const char* name) {
  h5::check_status(H5Ldelete(file, name, H5P_DEFAULT), file, std::string("delete /") + name);
}

void flush(hid_t file) { h5::check_status(H5Fflush(file, H5F_SCOPE_GLOBAL), file, "flush"); }

}  // namespace

void write_checkpoint(RunFileWriter& writer, const CheckpointRecord& record) {
  // file_id() throws once the writer is finished.
  write_checkpoint_into(writer.file_id(), H5P_DEFAULT, record);
}

namespace {

// Writes the scalars and, through `write_arrays`, the arrays into /checkpoint_new, which
// then takes the place of /checkpoint.
void write_staged(hid_t file, const CheckpointRecord& record,
                  const std::function<void(hid_t group)>& write_arrays) {
  // A staging group left by a crash during an earlier write is incomplete by definition.
  if (h5::has_link(file, kStaging)) delete_link(file, kStaging);
  {
    h5::Group group(h5::check_id(H5Gcreate2(file, kStaging, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                 file, std::string("create /") + kStaging));
    const hid_t g = group.get();
    write_arrays(g);
    // The scalars after the arrays: an attribute that overflows the group's object header
    // takes a small block of the file's free space, and taken first it splits the space
    // the previous checkpoint left, so that the next arrays no longer fit there and the
    // file grows by one checkpoint's largest array (240 MB at 1M particles).
    h5::write_int_attribute(g, "format_version", kFormatVersion);
    h5::write_int64_attribute(g, "step", record.step);
    h5::write_double_attribute(g, "time", record.time);
    h5::write_int64_attribute(g, "samples_written", record.samples_written);
    h5::write_int64_attribute(g, "snapshots_written", record.snapshots_written);
    h5::write_int64_attribute(g, "entry_state_changes", record.entry_state_changes);
    if (record.energy_reference)
      h5::write_double_attribute(g, "energy_reference", *record.energy_reference);
  }
  // The new checkpoint is on disk in full before the old one goes: from here on a crash
  // leaves one or the other, and /checkpoint never names a partial group.
  flush(file);
  if (h5::has_link(file, kGroup)) delete_link(file, kGroup);
  h5::check_status(H5Lmove(file, kStaging, file, kGroup, H5P_DEFAULT, H5P_DEFAULT), file,
                   std::string("rename /") + kStaging + " to /" + kGroup);
  flush(file);
}

}  // namespace

void write_checkpoint_into(std::int64_t file_id, std::int64_t transfer,
                           const CheckpointRecord& record) {
  const hid_t file = static_cast<hid_t>(file_id);
  const h5::ScopedErrorSilence silence;
  // Checked before anything is touched, so a bad record leaves the previous checkpoint.
  check_record(h5::describe_location(file), record);
  write_staged(file, record,
               [&](hid_t g) { write_state_arrays(g, record, static_cast<hid_t>(transfer)); });
}

void write_checkpoint_arrays_into(std::int64_t file_id, std::int64_t transfer,
                                  CheckpointRecord& record, std::size_t particles,
                                  std::size_t entries, std::size_t pieces,
                                  const CheckpointArrayFill& fill) {
  const hid_t file = static_cast<hid_t>(file_id);
  const h5::ScopedErrorSilence silence;
  if (record.history_size < 0)
    throw std::invalid_argument(h5::describe_location(file) + ": checkpoint history_size " +
                                std::to_string(record.history_size) + " is negative");
  if (pieces == 0) throw std::invalid_argument("write_checkpoint_arrays_into: no pieces");
  const hsize_t total_particles = record.particle_rows.total_or(particles);
  const hsize_t total_entries = record.entry_rows.total_or(entries);
  write_staged(file, record, [&](hid_t g) {
    h5::write_int_attribute(g, "history_size", record.history_size);
    write_wall_attributes(g, record);
    for_each_array(record, [&](const char* name, auto& values, const Shape& shape) {
      using T = typename std::remove_cvref_t<decltype(values)>::value_type;
      const bool per_particle = shape.rows == Rows::kParticles;
      const RowWindow& window = per_particle ? record.particle_rows : record.entry_rows;
      const std::size_t rows = per_particle ? particles : entries;
      const h5::Dataset dataset =
          h5::create_table<T>(g, name, dims_of(shape, total_particles, total_entries));
      const hsize_t first = window.whole() ? 0 : static_cast<hsize_t>(window.first);
      for (std::size_t k = 0; k < pieces; ++k) {
        const std::size_t begin = rows * k / pieces, end = rows * (k + 1) / pieces;
        fill(name, record, begin, end - begin);
        const std::vector<hsize_t> dims = dims_of(shape, end - begin, end - begin);
        const hsize_t expected = dims.size() == 2 ? dims[0] * dims[1] : dims[0];
        // Before the group takes the place of /checkpoint: a wrong length leaves the old one.
        if (values.size() != expected)
          throw std::invalid_argument(h5::describe_location(g) + ": checkpoint array '" + name +
                                      "' has " + std::to_string(values.size()) +
                                      " values in a piece, expected " + std::to_string(expected));
        h5::write_table_rows<T>(g, name, dataset.get(), std::span<const T>(values), dims,
                                first + begin, static_cast<hid_t>(transfer));
      }
      std::vector<T>().swap(values);
    });
  });
}

// The checkpoint's group, its format checked, and its scalars (validated).
static CheckpointRecord read_checkpoint_scalars_of(const std::string& path, hid_t file) {
  if (!h5::has_link(file, kGroup)) {
    throw std::runtime_error(path + ": has no /checkpoint, so the run cannot be continued");
  }
  const h5::Group group = h5::open_group(file, kGroup);
  const hid_t g = group.get();
  const StateOrigin origin{path, std::string("/") + kGroup};
  if (h5::has_attribute(g, "format_version") &&
      h5::read_int64_attribute(g, "format_version") > kFormatVersion) {
    throw FileError(origin.file, origin.group, "written in a newer checkpoint format");
  }

  CheckpointRecord record;
  record.step = h5::read_int64_attribute(g, "step");
  record.time = h5::read_double_attribute(g, "time");
  record.samples_written = h5::read_int64_attribute(g, "samples_written");
  record.snapshots_written = h5::read_int64_attribute(g, "snapshots_written");
  record.entry_state_changes = h5::read_int64_attribute(g, "entry_state_changes");
  if (h5::has_attribute(g, "energy_reference"))
    record.energy_reference = h5::read_double_attribute(g, "energy_reference");
  validate_checkpoint_scalars(record, origin);
  return record;
}

CheckpointRecord read_checkpoint(const std::string& path) {
  return read_or_refuse(path, [&] {
    const h5::ScopedErrorSilence silence;
    const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
    CheckpointRecord record = read_checkpoint_scalars_of(path, file.get());
    const h5::Group group = h5::open_group(file.get(), kGroup);
    read_state_arrays(group.get(), {path, std::string("/") + kGroup}, record);
    return record;
  });
}

CheckpointRecord read_checkpoint_scalars(const std::string& path) {
  return read_or_refuse(path, [&] {
    const h5::ScopedErrorSilence silence;
    const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
    return read_checkpoint_scalars_of(path, file.get());
  });
}

void write_state_arrays(hid_t g, const CheckpointRecord& record, hid_t transfer) {
  check_record(h5::describe_location(g), record);
  h5::write_int_attribute(g, "history_size", record.history_size);
  write_wall_attributes(g, record);
  const hsize_t particles = record.id.size();
  const hsize_t entries = record.owner_id.size();
  for_each_array(record, [&](const char* name, const auto& values, const Shape& shape) {
    using T = typename std::remove_cvref_t<decltype(values)>::value_type;
    const RowWindow& rows =
        shape.rows == Rows::kParticles ? record.particle_rows : record.entry_rows;
    h5::write_dataset_rows<T>(g, name, std::span<const T>(values),
                              dims_of(shape, particles, entries), rows, transfer);
  });
}

void write_wall_attributes(hid_t g, const CheckpointRecord& record) {
  if (record.wall_state.empty() && record.wall_history_size == 0) return;
  h5::write_int_attribute(g, "wall_history_size", record.wall_history_size);
  h5::write_string_attribute(g, "wall_names", record.wall_names);
  h5::write_double_array_attribute(g, "wall_state", record.wall_state);
}

StateLayout read_state_layout(hid_t g, const StateOrigin& origin) {
  const std::int64_t history_size = h5::read_int64_attribute(g, "history_size");
  if (history_size < 0 || history_size > std::numeric_limits<int>::max()) {
    throw FileError(origin.file, origin.group,
                    "invalid history_size " + std::to_string(history_size));
  }
  StateLayout layout{static_cast<int>(history_size), first_dim(g, "id"), first_dim(g, "owner_id")};
  if (h5::has_attribute(g, "wall_state")) {
    const std::int64_t wall_history = h5::read_int64_attribute(g, "wall_history_size");
    if (wall_history < 0 || wall_history > 1024)
      throw FileError(origin.file, origin.group,
                      "invalid wall_history_size " + std::to_string(wall_history));
    layout.wall_history_size = static_cast<int>(wall_history);
    layout.wall_names = h5::read_string_attribute(g, "wall_names");
    layout.wall_state = h5::read_double_array_attribute(g, "wall_state");
  }
  CheckpointRecord shapes;
  shapes.history_size = layout.history_size;
  shapes.wall_history_size = layout.wall_history_size;
  for_each_array(shapes, [&](const char* name, auto& values, const Shape& shape) {
    using T = typename std::remove_cvref_t<decltype(values)>::value_type;
    const H5T_class_t wanted = std::is_floating_point_v<T> ? H5T_FLOAT : H5T_INTEGER;
    if (h5::dataset_type_class(g, name) != wanted)
      throw FileError(origin.file, origin.group + "/" + name,
                      std::is_floating_point_v<T> ? "is not a floating-point dataset"
                                                  : "is not an integer dataset");
    h5::Dataset dataset(h5::check_id(H5Dopen2(g, name, H5P_DEFAULT), g,
                                     std::string("open dataset '") + name + "'"));
    const std::vector<hsize_t> dims = h5::dataset_dims(dataset.get());
    const std::vector<hsize_t> expected = dims_of(shape, layout.particles, layout.entries);
    if (dims != expected) {
      throw FileError(origin.file, origin.group + "/" + name,
                      "shape " + describe_dims(dims) + ", expected " + describe_dims(expected));
    }
  });
  return layout;
}

void read_state_arrays(hid_t g, const StateOrigin& origin, CheckpointRecord& record) {
  const StateLayout layout = read_state_layout(g, origin);
  record.history_size = layout.history_size;
  record.wall_history_size = layout.wall_history_size;
  record.wall_names = layout.wall_names;
  record.wall_state = layout.wall_state;
  for_each_array(record, [&](const char* name, auto& values, const Shape&) {
    using T = typename std::remove_cvref_t<decltype(values)>::value_type;
    values = h5::read_dataset<T>(g, name);
  });
}

bool has_checkpoint(const std::string& path) {
  const h5::ScopedErrorSilence silence;
  const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
  return h5::has_link(file.get(), kGroup);
}

}  // namespace granwave
