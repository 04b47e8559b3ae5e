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

// What one array's rows count: particles (N) or contact list entries (E).
enum class Rows { kParticles, kEntries };
struct Shape {
  Rows rows;
  hsize_t width;  // values per row
  bool matrix;    // stored as [rows, width] rather than [rows]
};

// Every array of the record with its dataset name and shape. One list serves checking,
// writing and reading, so that the three cannot drift apart. Record is CheckpointRecord,
// const or not; history_size must be set (and non-negative) before the call.
template <class Record, class Visit>
void for_each_array(Record& r, Visit&& visit) {
  const Shape n{Rows::kParticles, 1, false};
  const Shape n3{Rows::kParticles, 3, true};
  const Shape e{Rows::kEntries, 1, false};
  const Shape e3{Rows::kEntries, 3, true};
  const Shape eh{Rows::kEntries, static_cast<hsize_t>(r.history_size), true};
  visit("id", r.id, n);
  visit("layer", r.layer, n);
  visit("fixed", r.fixed, n);
  visit("radius", r.radius, n);
  visit("mass", r.mass, n);
  visit("inertia", r.inertia, n);
  visit("inv_mass", r.inv_mass, n);
  visit("inv_inertia", r.inv_inertia, n);
  visit("position", r.position, n3);
  visit("velocity", r.velocity, n3);
  visit("angular_velocity", r.angular_velocity, n3);
  visit("force", r.force, n3);
  visit("torque", r.torque, n3);
  visit("position0", r.position0, n3);
  visit("rotation", r.rotation, n3);
  visit("owner_id", r.owner_id, e);
  visit("partner_id", r.partner_id, e);
  visit("shift", r.shift, e3);
  visit("touching", r.touching, e);
  visit("history", r.history, eh);
}

std::vector<hsize_t> dims_of(const Shape& shape, hsize_t particles, hsize_t entries) {
  const hsize_t rows = shape.rows == Rows::kParticles ? particles : entries;
  if (shape.matrix) return {rows, shape.width};
  return {rows};
}

std::string describe_dims(const std::vector<hsize_t>& dims) {
  std::string text = "[";
  for (std::size_t k = 0; k < dims.size(); ++k) {
    if (k > 0) text += ',';
    text += std::to_string(dims[k]);
  }
  return text + "]";
}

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
    h5::write_int_attribute(g, "format_version", kFormatVersion);
    h5::write_int64_attribute(g, "step", record.step);
    h5::write_double_attribute(g, "time", record.time);
    h5::write_int64_attribute(g, "samples_written", record.samples_written);
    h5::write_int64_attribute(g, "snapshots_written", record.snapshots_written);
    h5::write_int64_attribute(g, "entry_state_changes", record.entry_state_changes);
    write_arrays(g);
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
                                  std::size_t entries, const CheckpointArrayFill& fill) {
  const hid_t file = static_cast<hid_t>(file_id);
  const h5::ScopedErrorSilence silence;
  if (record.history_size < 0)
    throw std::invalid_argument(h5::describe_location(file) + ": checkpoint history_size " +
                                std::to_string(record.history_size) + " is negative");
  write_staged(file, record, [&](hid_t g) {
    h5::write_int_attribute(g, "history_size", record.history_size);
    for_each_array(record, [&](const char* name, auto& values, const Shape& shape) {
      using T = typename std::remove_cvref_t<decltype(values)>::value_type;
      fill(name, record);
      const std::vector<hsize_t> dims = dims_of(shape, particles, entries);
      const hsize_t expected = dims.size() == 2 ? dims[0] * dims[1] : dims[0];
      // Before the group takes the place of /checkpoint: a wrong length leaves the old one.
      if (values.size() != expected)
        throw std::invalid_argument(h5::describe_location(g) + ": checkpoint array '" + name +
                                    "' has " + std::to_string(values.size()) +
                                    " values, expected " + std::to_string(expected));
      const RowWindow& rows =
          shape.rows == Rows::kParticles ? record.particle_rows : record.entry_rows;
      h5::write_dataset_rows<T>(g, name, std::span<const T>(values), dims, rows,
                                static_cast<hid_t>(transfer));
      std::vector<T>().swap(values);
    });
  });
}

static CheckpointRecord read_checkpoint_unguarded(const std::string& path) {
  const h5::ScopedErrorSilence silence;
  const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
  if (!h5::has_link(file.get(), kGroup)) {
    throw std::runtime_error(path + ": has no /checkpoint, so the run cannot be continued");
  }
  const h5::Group group = h5::open_group(file.get(), kGroup);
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
  validate_checkpoint_scalars(record, origin);
  read_state_arrays(g, origin, record);
  return record;
}

CheckpointRecord read_checkpoint(const std::string& path) {
  return read_or_refuse(path, [&] { return read_checkpoint_unguarded(path); });
}

void write_state_arrays(hid_t g, const CheckpointRecord& record, hid_t transfer) {
  check_record(h5::describe_location(g), record);
  h5::write_int_attribute(g, "history_size", record.history_size);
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

void read_state_arrays(hid_t g, const StateOrigin& origin, CheckpointRecord& record) {
  const std::int64_t history_size = h5::read_int64_attribute(g, "history_size");
  if (history_size < 0 || history_size > std::numeric_limits<int>::max()) {
    throw FileError(origin.file, origin.group,
                    "invalid history_size " + std::to_string(history_size));
  }
  record.history_size = static_cast<int>(history_size);

  const hsize_t particles = first_dim(g, "id");
  const hsize_t entries = first_dim(g, "owner_id");
  for_each_array(record, [&](const char* name, auto& values, const Shape& shape) {
    using T = typename std::remove_cvref_t<decltype(values)>::value_type;
    const H5T_class_t wanted = std::is_floating_point_v<T> ? H5T_FLOAT : H5T_INTEGER;
    if (h5::dataset_type_class(g, name) != wanted)
      throw FileError(origin.file, origin.group + "/" + name,
                      std::is_floating_point_v<T> ? "is not a floating-point dataset"
                                                  : "is not an integer dataset");
    std::vector<hsize_t> dims;
    values = h5::read_dataset<T>(g, name, &dims);
    const std::vector<hsize_t> expected = dims_of(shape, particles, entries);
    if (dims != expected) {
      throw FileError(origin.file, origin.group + "/" + name,
                      "shape " + describe_dims(dims) + ", expected " + describe_dims(expected));
    }
  });
}

bool has_checkpoint(const std::string& path) {
  const h5::ScopedErrorSilence silence;
  const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
  return h5::has_link(file.get(), kGroup);
}

}  // namespace granwave
