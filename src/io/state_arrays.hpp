#pragma once
// The particle and contact-list arrays of a CheckpointRecord as datasets of one HDF5 group
// (layout in granwave/io/checkpoint.hpp). Shared by /checkpoint of run files and by
// packing files, so that a saved packing carries exactly what a restart carries.
#include <hdf5.h>

#include <string>
#include <vector>

#include "granwave/io/checkpoint.hpp"
#include "granwave/io/state_validation.hpp"

namespace granwave {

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
  if (r.wall_history_size > 0)
    visit("wall_history", r.wall_history,
          Shape{Rows::kParticles, static_cast<hsize_t>(r.wall_history_size), true});
}

inline std::vector<hsize_t> dims_of(const Shape& shape, hsize_t particles, hsize_t entries) {
  const hsize_t rows = shape.rows == Rows::kParticles ? particles : entries;
  if (shape.matrix) return {rows, shape.width};
  return {rows};
}

inline std::string describe_dims(const std::vector<hsize_t>& dims) {
  std::string text = "[";
  for (std::size_t k = 0; k < dims.size(); ++k) {
    if (k > 0) text += ',';
    text += std::to_string(dims[k]);
  }
  return text + "]";
}

// Writes history_size and every array into `group`; throws std::invalid_argument for
// arrays of inconsistent lengths before writing anything. With the record's row windows
// and a collective `transfer`, every rank writes its rows of one shared file.
void write_state_arrays(hid_t group, const CheckpointRecord& record, hid_t transfer = H5P_DEFAULT);
// The layout of a state group: history_size and the rows of its particle and entry
// arrays, every array's type and shape checked (FileError naming `origin`), nothing read.
struct StateLayout {
  int history_size = 0;
  hsize_t particles = 0, entries = 0;
  // The walls' part (checkpoint.hpp); absent in files without walls.
  int wall_history_size = 0;
  std::string wall_names;
  std::vector<double> wall_state;
};
// The attributes of the walls' part (none for a record without walls).
void write_wall_attributes(hid_t group, const CheckpointRecord& record);
StateLayout read_state_layout(hid_t group, const StateOrigin& origin);
// Reads them back into `record` (its scalars other than history_size are left alone),
// checking types and shapes (FileError naming `origin`); the values are the caller's to
// check (validate_state), since only it knows the bar's number of layers.
void read_state_arrays(hid_t group, const StateOrigin& origin, CheckpointRecord& record);

}  // namespace granwave
