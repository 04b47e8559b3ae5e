// /packing and /packing/contacts of the run file (see granwave/io/packing_groups.hpp).
#include "granwave/io/packing_groups.hpp"

#include <stdexcept>

#include "granwave/io/hdf5_io.hpp"
#include "run_file_layout.hpp"

namespace granwave {
using io_detail::write_attribute_units;
using io_detail::write_units;

void write_packing_group(std::int64_t file_id, std::int64_t transfer_id,
                         const PackingRecord& packing) {
  const hid_t file = static_cast<hid_t>(file_id), transfer = static_cast<hid_t>(transfer_id);
  const std::size_t n = packing.id.size();
  if (packing.radius.size() != n || packing.position0.size() != 3 * n ||
      packing.layer.size() != n || packing.fixed.size() != n) {
    throw std::invalid_argument(h5::describe_location(file) +
                                ": packing arrays of inconsistent lengths");
  }
  const h5::ScopedErrorSilence silence;
  h5::Group group = h5::open_or_create_group(file, "packing");
  const hid_t g = group.get();
  const RowWindow& rows = packing.rows;
  h5::write_dataset_rows<std::int64_t>(g, "id", packing.id, {n}, rows, transfer);
  write_units(
      h5::write_dataset_rows<double>(g, "radius", packing.radius, {n}, rows, transfer).get(), "m");
  write_units(
      h5::write_dataset_rows<double>(g, "position0", packing.position0, {n, 3}, rows, transfer)
          .get(),
      "m");
  h5::write_dataset_rows<std::int32_t>(g, "layer", packing.layer, {n}, rows, transfer);
  h5::write_dataset_rows<std::uint8_t>(g, "fixed", packing.fixed, {n}, rows, transfer);
  h5::write_double_attribute(g, "coordination_number", packing.coordination_number);
  h5::write_int64_attribute(g, "n_contacts", packing.n_contacts);
  h5::write_double_attribute(g, "volume_fraction", packing.volume_fraction);
  h5::write_double_array_attribute(g, "box_lo", packing.box_lo);
  h5::write_double_array_attribute(g, "box_hi", packing.box_hi);
  h5::write_double_attribute(g, "layer_spacing", packing.layer_spacing);
  for (const char* name : {"box_lo", "box_hi", "layer_spacing"})
    write_attribute_units(g, name, "m");
}

void write_contacts_group(std::int64_t file_id, std::int64_t transfer_id,
                          const ContactNetworkRecord& contacts) {
  const hid_t file = static_cast<hid_t>(file_id), transfer = static_cast<hid_t>(transfer_id);
  const std::size_t c = contacts.overlap.size();
  if (contacts.pairs.size() != 2 * c || contacts.normal.size() != 3 * c ||
      contacts.branch.size() != 3 * c || contacts.kn.size() != c || contacts.kt.size() != c) {
    throw std::invalid_argument(h5::describe_location(file) +
                                ": contact arrays of inconsistent lengths");
  }
  const h5::ScopedErrorSilence silence;
  h5::Group packing = h5::open_or_create_group(file, "packing");
  h5::Group group = h5::open_or_create_group(packing.get(), "contacts");
  const hid_t g = group.get();
  const RowWindow& rows = contacts.rows;
  const auto write = [&](const char* name, std::span<const double> values, hsize_t width,
                         const char* units) {
    std::vector<hsize_t> dims{c};
    if (width > 1) dims.push_back(width);
    h5::Dataset d = h5::write_dataset_rows<double>(g, name, values, dims, rows, transfer);
    if (units) write_units(d.get(), units);
  };
  h5::write_dataset_rows<std::int64_t>(g, "pairs", contacts.pairs, {c, 2}, rows, transfer);
  write("normal", contacts.normal, 3, nullptr);
  write("branch", contacts.branch, 3, "m");
  write("overlap", contacts.overlap, 1, "m");
  write("kn", contacts.kn, 1, "N/m");
  write("kt", contacts.kt, 1, "N/m");
}

}  // namespace granwave
