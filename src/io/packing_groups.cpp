// /packing, /packing/contacts and the snapshots of the run file (see
// granwave/io/packing_groups.hpp).
#include "granwave/io/packing_groups.hpp"

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "granwave/io/hdf5_io.hpp"
#include "run_file_layout.hpp"
#include "xdmf.hpp"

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

namespace {

// Every array of /packing/contacts: name, values per row, units.
struct ContactArray {
  const char* name;
  hsize_t width;
  const char* units;
};
constexpr ContactArray kContactArrays[] = {{"pairs", 2, nullptr}, {"normal", 3, nullptr},
                                           {"branch", 3, "m"},    {"overlap", 1, "m"},
                                           {"kn", 1, "N/m"},      {"kt", 1, "N/m"}};

// The record's array of that name (pairs is the one of integers).
template <class Record>
auto& contact_doubles(Record& c, std::string_view name) {
  if (name == "normal") return c.normal;
  if (name == "branch") return c.branch;
  if (name == "overlap") return c.overlap;
  if (name == "kn") return c.kn;
  return c.kt;
}

// Writes the record's array `a` (all of it: `contacts` rows here) into the group.
void write_contact_array(hid_t g, const ContactArray& a, const ContactNetworkRecord& record,
                         std::size_t contacts, hid_t transfer) {
  const std::string_view name = a.name;
  const std::size_t held =
      name == "pairs" ? record.pairs.size() : contact_doubles(record, name).size();
  if (held != a.width * contacts)
    throw std::invalid_argument(h5::describe_location(g) + ": contact array '" + a.name + "' has " +
                                std::to_string(held) + " values, expected " +
                                std::to_string(a.width * contacts));
  std::vector<hsize_t> dims{contacts};
  if (a.width > 1) dims.push_back(a.width);
  h5::Dataset d = name == "pairs"
                      ? h5::write_dataset_rows<std::int64_t>(g, a.name, record.pairs, dims,
                                                             record.rows, transfer)
                      : h5::write_dataset_rows<double>(g, a.name, contact_doubles(record, name),
                                                       dims, record.rows, transfer);
  if (a.units) write_units(d.get(), a.units);
}

h5::Group contacts_group(hid_t file) {
  h5::Group packing = h5::open_or_create_group(file, "packing");
  return h5::open_or_create_group(packing.get(), "contacts");
}

}  // namespace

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
  const h5::Group group = contacts_group(file);
  for (const ContactArray& a : kContactArrays)
    write_contact_array(group.get(), a, contacts, c, transfer);
}

void write_contacts_group_arrays(std::int64_t file_id, std::int64_t transfer_id,
                                 ContactNetworkRecord& record, std::size_t contacts,
                                 const ContactArrayFill& fill) {
  const hid_t file = static_cast<hid_t>(file_id), transfer = static_cast<hid_t>(transfer_id);
  const h5::ScopedErrorSilence silence;
  const h5::Group group = contacts_group(file);
  for (const ContactArray& a : kContactArrays) {
    fill(a.name, record);
    write_contact_array(group.get(), a, record, contacts, transfer);
    std::vector<std::int64_t>().swap(record.pairs);
    for (auto* v : {&record.normal, &record.branch, &record.overlap, &record.kn, &record.kt})
      std::vector<double>().swap(*v);
  }
}

namespace {

// The XDMF vertex list 0..N-1 of a snapshot: a hard link to the previous snapshot's when
// that has as many particles (so that it is stored once), else this rank's rows of a new one.
void write_connectivity(hid_t snapshots, hid_t group, int index, std::size_t held,
                        const RowWindow& rows, hid_t transfer) {
  const auto total = static_cast<hsize_t>(rows.total_or(static_cast<std::int64_t>(held)));
  if (h5::has_link(group, "connectivity"))  // left by an earlier failed attempt
    h5::check_status(H5Ldelete(group, "connectivity", H5P_DEFAULT), group,
                     "replace the XDMF connectivity");
  const std::string previous = index > 0 ? io_detail::snapshot_group_name(index - 1) : "";
  if (!previous.empty() && h5::has_link(snapshots, previous)) {
    h5::Group before = h5::open_group(snapshots, previous);
    if (h5::has_link(before.get(), "connectivity")) {
      h5::Dataset vertices(h5::check_id(H5Dopen2(before.get(), "connectivity", H5P_DEFAULT),
                                        before.get(), "open the XDMF connectivity"));
      const std::vector<hsize_t> dims = h5::dataset_dims(vertices.get());
      if (dims.size() == 1 && dims[0] == total) {
        h5::check_status(H5Lcreate_hard(before.get(), "connectivity", group, "connectivity",
                                        H5P_DEFAULT, H5P_DEFAULT),
                         group, "link the XDMF connectivity");
        return;
      }
    }
  }
  std::vector<std::int64_t> vertices(held);
  for (std::size_t i = 0; i < held; ++i) vertices[i] = rows.first + static_cast<std::int64_t>(i);
  h5::write_dataset_rows<std::int64_t>(group, "connectivity", vertices, {held}, rows, transfer);
}

}  // namespace

void write_snapshot_group(std::int64_t file_id, std::int64_t transfer_id, int index,
                          const SnapshotRecord& snapshot) {
  const hid_t file = static_cast<hid_t>(file_id), transfer = static_cast<hid_t>(transfer_id);
  const std::size_t n = snapshot.id.size();
  if (snapshot.position.size() != 3 * n || snapshot.velocity.size() != 3 * n ||
      snapshot.angular_velocity.size() != 3 * n || snapshot.force.size() != 3 * n ||
      snapshot.radius.size() != n) {
    throw std::invalid_argument(h5::describe_location(file) +
                                ": snapshot arrays of inconsistent lengths");
  }
  const h5::ScopedErrorSilence silence;
  h5::Group snapshots = h5::open_or_create_group(file, "snapshots");
  h5::Group group =
      h5::open_or_create_group(snapshots.get(), io_detail::snapshot_group_name(index));
  const hid_t g = group.get();
  h5::write_double_attribute(g, "time", snapshot.time);
  write_attribute_units(g, "time", "s");
  const RowWindow& rows = snapshot.rows;
  write_connectivity(snapshots.get(), g, index, n, rows, transfer);
  h5::write_dataset_rows<std::int64_t>(g, "id", snapshot.id, {n}, rows, transfer);
  const auto write = [&](const char* name, std::span<const double> values, hsize_t width,
                         const char* units) {
    std::vector<hsize_t> dims{n};
    if (width > 1) dims.push_back(width);
    write_units(h5::write_dataset_rows<double>(g, name, values, dims, rows, transfer).get(), units);
  };
  write("position", snapshot.position, 3, "m");
  write("velocity", snapshot.velocity, 3, "m/s");
  write("angular_velocity", snapshot.angular_velocity, 3, "rad/s");
  write("force", snapshot.force, 3, "N");
  write("radius", snapshot.radius, 1, "m");
}

}  // namespace granwave
