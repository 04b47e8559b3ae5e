// Packing files (see granwave/io/packing_file.hpp).
#include "granwave/io/packing_file.hpp"

#include <span>
#include <stdexcept>

#include "granwave/io/file_error.hpp"
#include "granwave/io/file_kind.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/staged_file.hpp"
#include "granwave/io/state_validation.hpp"
#include "relax_attributes.hpp"
#include "run_file_layout.hpp"
#include "state_arrays.hpp"

namespace granwave {
namespace {

void write_contents(hid_t root, const PackingFileRecord& record) {
  h5::write_string_attribute(root, "granwave_version", record.granwave_version);
  h5::write_string_attribute(root, "input", record.input_toml);
  write_file_kind(root, file_kind::packing);
  h5::write_int_attribute(root, "complete", 0);
  {
    const h5::Group packing = h5::open_or_create_group(root, "packing");
    const hid_t g = packing.get();
    h5::write_int_attribute(g, "n_layers", record.n_layers);
    h5::write_double_attribute(g, "layer_spacing", record.layer_spacing);
    h5::write_double_array_attribute(g, "box_lo", record.box_lo);
    h5::write_double_array_attribute(g, "box_hi", record.box_hi);
    const std::array<double, 3> periodic{double(record.periodic[0]), double(record.periodic[1]),
                                         double(record.periodic[2])};
    h5::write_double_array_attribute(g, "periodic", periodic);
    for (const char* name : {"layer_spacing", "box_lo", "box_hi"})
      io_detail::write_attribute_units(g, name, "m");
    const h5::Dataset layer_z = h5::write_dataset<double>(
        g, "layer_z", std::span<const double>(record.layer_z), {record.layer_z.size()});
    io_detail::write_units(layer_z.get(), "m");
    const h5::Group state = h5::open_or_create_group(g, "state");
    write_state_arrays(state.get(), record.state);
  }
  const h5::Group relax = h5::open_or_create_group(root, "relax");
  write_relax_attributes(relax.get(), record.relax);
  h5::write_int_attribute(root, "complete", 1);
}

}  // namespace

void write_packing_file(const std::string& path, const PackingFileRecord& record) {
  write_staged_file(path, [&](hid_t root) { write_contents(root, record); });
}

// Everything but the state's arrays, the frame validated.
static PackingFileRecord read_header_of(const std::string& path, hid_t root) {
  require_file_kind(root, path, file_kind::packing, "packing.type = \"file\"");
  if (h5::read_int64_attribute(root, "complete") != 1)
    throw std::runtime_error(path + ": incomplete packing file");
  PackingFileRecord record;
  record.granwave_version = h5::read_string_attribute(root, "granwave_version");
  record.input_toml = h5::read_string_attribute(root, "input");
  const h5::Group packing = h5::open_group(root, "packing");
  const hid_t g = packing.get();
  record.n_layers = static_cast<int>(h5::read_int64_attribute(g, "n_layers"));
  record.layer_spacing = h5::read_double_attribute(g, "layer_spacing");
  const auto lo = h5::read_double_array_attribute(g, "box_lo");
  const auto hi = h5::read_double_array_attribute(g, "box_hi");
  const auto periodic = h5::read_double_array_attribute(g, "periodic");
  if (lo.size() != 3 || hi.size() != 3 || periodic.size() != 3)
    throw FileError(path, "/packing", "box_lo, box_hi and periodic need 3 values");
  for (int d = 0; d < 3; ++d) {
    record.box_lo[d] = lo[d];
    record.box_hi[d] = hi[d];
    record.periodic[d] = periodic[d] != 0.0;
  }
  record.layer_z = h5::read_dataset<double>(g, "layer_z");
  validate_packing_frame(record, path);
  const h5::Group relax = h5::open_group(root, "relax");
  record.relax = read_relax_attributes(relax.get());
  return record;
}

static PackingFileRecord read_packing_file_unguarded(const std::string& path) {
  const h5::ScopedErrorSilence silence;
  const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
  PackingFileRecord record = read_header_of(path, file.get());
  const h5::Group state = h5::open_group(file.get(), "packing");
  const h5::Group arrays = h5::open_group(state.get(), "state");
  const StateOrigin origin{path, "/packing/state"};
  read_state_arrays(arrays.get(), origin, record.state);
  validate_packing_geometry(record, path);
  validate_state(record.state, origin, record.n_layers);
  validate_placement(record.state, origin, packing_frame(record));
  return record;
}

PackingFileRecord read_packing_file(const std::string& path) {
  return read_or_refuse(path, [&] { return read_packing_file_unguarded(path); });
}

PackingFileRecord read_packing_header(const std::string& path) {
  return read_or_refuse(path, [&] {
    const h5::ScopedErrorSilence silence;
    const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
    return read_header_of(path, file.get());
  });
}

PlacementFrame packing_frame(const PackingFileRecord& record) {
  PlacementFrame frame{.layer_z = record.layer_z, .layer_spacing = record.layer_spacing};
  for (int d = 0; d < 3; ++d) {
    frame.lo[d] = record.box_lo[d];
    frame.hi[d] = record.box_hi[d];
    frame.periodic[d] = record.periodic[d];
  }
  return frame;
}

void write_relax_record(RunFileWriter& writer, const RelaxRecord& relax) {
  const hid_t file = static_cast<hid_t>(writer.file_id());
  const h5::ScopedErrorSilence silence;
  const h5::Group group = h5::open_or_create_group(file, "relax");
  write_relax_attributes(group.get(), relax);
}

bool read_relax_record(const std::string& run_file, RelaxRecord& relax) {
  const h5::ScopedErrorSilence silence;
  const h5::File file = h5::open_file(run_file, H5F_ACC_RDONLY);
  if (!h5::has_link(file.get(), "relax")) return false;
  const h5::Group group = h5::open_group(file.get(), "relax");
  relax = read_relax_attributes(group.get());
  return true;
}

}  // namespace granwave
