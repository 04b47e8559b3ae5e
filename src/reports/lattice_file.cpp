#include "granwave/reports/lattice_file.hpp"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "granwave/io/file_error.hpp"
#include "granwave/io/file_kind.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/staged_file.hpp"

namespace granwave {

namespace {

std::string joined_labels(const Dispersion& d) {
  std::string out;
  for (const std::string& l : d.labels) out += (out.empty() ? "" : " ") + l;
  return out;
}

void write_contents(hid_t file, const LatticeResult& r, const std::string& version) {
  h5::write_string_attribute(file, "granwave_version", version);
  h5::write_string_attribute(file, "input", r.input_toml);
  write_file_kind(file, file_kind::lattice);
  h5::write_int_attribute(file, "complete", 0);
  const h5::Group g = h5::open_or_create_group(file, "lattice");
  const Dispersion& d = r.dispersion;
  const hsize_t points = d.k.size();
  h5::write_dataset<double>(g.get(), "k", d.k, {points});
  std::vector<double> frequency(d.omega.size());
  for (std::size_t i = 0; i < d.omega.size(); ++i) frequency[i] = d.omega[i] / (2.0 * M_PI);
  h5::write_dataset<double>(g.get(), "frequency", frequency, {points, hsize_t(kBranches)});
  h5::write_dataset<double>(g.get(), "content", d.content, {points, hsize_t(kBranches), 6});
  h5::write_string_attribute(g.get(), "labels", joined_labels(d));
  const double direction[3] = {d.direction.x, d.direction.y, d.direction.z};
  h5::write_double_array_attribute(g.get(), "direction", direction);
  h5::write_double_attribute(g.get(), "zone_edge", r.zone_edge);
  h5::write_double_attribute(g.get(), "kn", r.parameters.kn);
  h5::write_double_attribute(g.get(), "kt", r.parameters.kt);
  h5::write_double_attribute(g.get(), "mass", r.parameters.mass);
  h5::write_double_attribute(g.get(), "inertia", r.parameters.inertia);
  h5::write_double_attribute(g.get(), "lever", r.parameters.lever);
  h5::write_double_attribute(g.get(), "preload", r.parameters.preload);
  h5::write_double_attribute(g.get(), "contact_distance", r.contact_distance);
  h5::write_double_attribute(g.get(), "slope_P", r.slopes.p);
  h5::write_double_array_attribute(g.get(), "slope_S", r.slopes.s);
}

}  // namespace

void write_lattice_file(const std::string& path, const LatticeResult& result,
                        const std::string& version) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  write_staged_file(path, [&](hid_t root) {
    write_contents(root, result, version);
    h5::write_int_attribute(root, "complete", 1);
  });
}

static LatticeResult read_lattice_file_unguarded(const std::string& path) {
  h5::ScopedErrorSilence quiet;
  const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
  require_file_kind(file.get(), path, file_kind::lattice, "the lattice-file reader");
  if (h5::read_int64_attribute(file.get(), "complete") != 1)
    throw std::runtime_error(path + ": lattice file is not complete");
  LatticeResult r;
  r.input_toml = h5::read_string_attribute(file.get(), "input");
  const h5::Group g = h5::open_group(file.get(), "lattice");
  Dispersion& d = r.dispersion;
  d.k = h5::read_dataset<double>(g.get(), "k");
  d.omega = h5::read_dataset<double>(g.get(), "frequency");
  for (double& f : d.omega) f *= 2.0 * M_PI;
  d.content = h5::read_dataset<double>(g.get(), "content");
  std::istringstream labels(h5::read_string_attribute(g.get(), "labels"));
  for (std::string& l : d.labels) labels >> l;
  const auto direction = h5::read_double_array_attribute(g.get(), "direction");
  if (direction.size() == 3) d.direction = {direction[0], direction[1], direction[2]};
  r.zone_edge = h5::read_double_attribute(g.get(), "zone_edge");
  r.parameters.kn = h5::read_double_attribute(g.get(), "kn");
  r.parameters.kt = h5::read_double_attribute(g.get(), "kt");
  r.parameters.mass = h5::read_double_attribute(g.get(), "mass");
  r.parameters.inertia = h5::read_double_attribute(g.get(), "inertia");
  r.parameters.lever = h5::read_double_attribute(g.get(), "lever");
  r.parameters.preload = h5::read_double_attribute(g.get(), "preload");
  r.contact_distance = h5::read_double_attribute(g.get(), "contact_distance");
  r.slopes.p = h5::read_double_attribute(g.get(), "slope_P");
  const auto s = h5::read_double_array_attribute(g.get(), "slope_S");
  if (s.size() == 2) r.slopes.s = {s[0], s[1]};
  return r;
}

LatticeResult read_lattice_file(const std::string& path) {
  return read_or_refuse(path, [&] { return read_lattice_file_unguarded(path); });
}

}  // namespace granwave
