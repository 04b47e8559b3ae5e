// The XDMF sidecar of the run file's snapshots (see xdmf.hpp).
#include "xdmf.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace granwave::io_detail {
namespace {

// XML-escapes text for use inside an attribute value or element content.
std::string escape_xml(const std::string& text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&apos;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

// One heavy-data array of a snapshot: `columns` is 3 for vectors, 0 for scalars.
void write_data_item(std::ostream& out, const std::string& h5_reference, int index,
                     std::int64_t particles, const char* dataset, int columns, bool integer) {
  out << "          <DataItem Dimensions=\"" << particles;
  if (columns > 0) out << ' ' << columns;
  out << "\" NumberType=\"" << (integer ? "Int" : "Float") << "\" Precision=\"8\""
      << " Format=\"HDF\">" << escape_xml(h5_reference) << ":/snapshots/"
      << snapshot_group_name(index) << '/' << dataset << "</DataItem>\n";
}

void write_attribute(std::ostream& out, const std::string& h5_reference,
                     const XdmfSnapshotEntry& entry, const char* name, bool vector, bool integer) {
  out << "        <Attribute Name=\"" << name << "\" AttributeType=\""
      << (vector ? "Vector" : "Scalar") << "\" Center=\"Node\">\n";
  write_data_item(out, h5_reference, entry.index, entry.particles, name, vector ? 3 : 0, integer);
  out << "        </Attribute>\n";
}

void write_grid(std::ostream& out, const std::string& h5_reference,
                const XdmfSnapshotEntry& entry) {
  out << "      <Grid Name=\"snapshot_" << snapshot_group_name(entry.index)
      << "\" GridType=\"Uniform\">\n";
  out << "        <Time Value=\"" << entry.time << "\"/>\n";
  // One vertex cell per particle. The connectivity must be explicit: ParaView's Xdmf3
  // readers make no cells from a Polyvertex topology without it, and a grid of bare points
  // shows nothing in the default representations.
  out << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << entry.particles
      << "\" NodesPerElement=\"1\">\n";
  write_data_item(out, h5_reference, entry.index, entry.particles, "connectivity", 0, true);
  out << "        </Topology>\n";
  out << "        <Geometry GeometryType=\"XYZ\">\n";
  write_data_item(out, h5_reference, entry.index, entry.particles, "position", 3, false);
  out << "        </Geometry>\n";
  write_attribute(out, h5_reference, entry, "velocity", true, false);
  write_attribute(out, h5_reference, entry, "angular_velocity", true, false);
  write_attribute(out, h5_reference, entry, "force", true, false);
  write_attribute(out, h5_reference, entry, "radius", false, false);
  write_attribute(out, h5_reference, entry, "id", false, true);
  out << "      </Grid>\n";
}

}  // namespace

std::string snapshot_group_name(int index) {
  char name[16];
  std::snprintf(name, sizeof name, "%06d", index);
  return name;
}

std::string xdmf_document(const std::string& h5_reference,
                          std::span<const XdmfSnapshotEntry> snapshots) {
  std::ostringstream out;
  out.imbue(std::locale::classic());  // a '.' decimal point whatever the user's locale
  out.precision(17);                  // times round-trip exactly
  out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfSnapshotEntry& entry : snapshots) {
    // A zero-sized array makes the XDMF readers fail; such a snapshot stays only in HDF5.
    if (entry.particles > 0) write_grid(out, h5_reference, entry);
  }
  out << "    </Grid>\n"
      << "  </Domain>\n"
      << "</Xdmf>\n";
  return out.str();
}

namespace {

// Writes `text` to `path` through path + ".tmp" and a rename: a reader sees either the old
// or the new file, never a half-written one.
void write_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const std::string temporary_path = path + ".tmp";
  {
    std::ofstream out(temporary_path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(temporary_path, ignored);
      throw std::runtime_error(temporary_path + ": failed to write the XDMF sidecar");
    }
  }
  std::error_code error;
  fs::rename(temporary_path, path, error);  // atomic replacement on POSIX
  if (error) {
    std::error_code ignored;
    fs::remove(temporary_path, ignored);
    throw std::runtime_error(path + ": failed to replace the XDMF sidecar: " + error.message());
  }
}

}  // namespace

void write_xdmf_sidecar(const std::string& h5_path, std::span<const XdmfSnapshotEntry> snapshots) {
  // The sidecar sits next to the HDF5 file, so the bare file name is the relative path.
  const std::string h5_reference = std::filesystem::path(h5_path).filename().string();
  write_atomically(h5_path + ".xdmf", xdmf_document(h5_reference, snapshots));
}

void move_xdmf_sidecar(const std::string& from_h5, const std::string& to_h5) {
  namespace fs = std::filesystem;
  const std::string from = from_h5 + ".xdmf", to = to_h5 + ".xdmf";
  std::error_code ignored;
  if (!fs::exists(from)) {
    fs::remove(to, ignored);  // the sidecar of the file that `to_h5` replaces
    return;
  }
  std::ifstream in(from, std::ios::binary);
  std::ostringstream read;
  read << in.rdbuf();
  std::string text = read.str();
  // Every reference is ">NAME:/snapshots/...", with NAME the escaped bare file name.
  const auto reference = [](const std::string& h5) {
    return ">" + escape_xml(fs::path(h5).filename().string()) + ":/snapshots/";
  };
  const std::string old_reference = reference(from_h5), new_reference = reference(to_h5);
  for (std::size_t at = text.find(old_reference); at != std::string::npos;
       at = text.find(old_reference, at + new_reference.size()))
    text.replace(at, old_reference.size(), new_reference);
  write_atomically(to, text);
  fs::remove(from, ignored);
}

}  // namespace granwave::io_detail
