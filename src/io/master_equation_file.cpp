// Master-equation files (see granwave/io/master_equation_file.hpp).
#include "granwave/io/master_equation_file.hpp"

#include <filesystem>
#include <span>
#include <stdexcept>

#include "granwave/io/file_error.hpp"
#include "granwave/io/file_kind.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/staged_file.hpp"

namespace granwave {
namespace {

void write_contents(hid_t root, const MasterEquationRecord& r) {
  const hsize_t samples = r.time.size(), bands = static_cast<hsize_t>(r.bands);
  if (r.tau.size() != samples || r.q.size() != samples * bands)
    throw std::invalid_argument("master-equation record: time, tau and q [samples x bands] " +
                                std::string("do not match"));
  write_file_kind(root, file_kind::master_equation);
  h5::write_string_attribute(root, "granwave_version", r.granwave_version);
  h5::write_int_attribute(root, "complete", 0);
  {
    const h5::Group g = h5::open_or_create_group(root, "master_equation");
    h5::write_int64_attribute(g.get(), "bands", r.bands);
    h5::write_double_attribute(g.get(), "c_hat", r.c_hat);
    h5::write_int64_array_attribute(g.get(), "modes", r.modes);
    h5::write_string_attribute(g.get(), "rates", r.rates);
    h5::write_string_attribute(g.get(), "method", r.method);
    h5::write_dataset<double>(g.get(), "time", std::span<const double>(r.time), {samples});
    h5::write_dataset<double>(g.get(), "tau", std::span<const double>(r.tau), {samples});
    h5::write_dataset<double>(g.get(), "q", std::span<const double>(r.q), {samples, bands});
  }
  h5::write_int_attribute(root, "complete", 1);
}

}  // namespace

void write_master_equation_file(const std::string& path, const MasterEquationRecord& record) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  write_staged_file(path, [&](hid_t root) { write_contents(root, record); });
}

static MasterEquationRecord read_master_equation_file_unguarded(const std::string& path) {
  const h5::ScopedErrorSilence silence;
  const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
  const hid_t root = file.get();
  require_file_kind(root, path, file_kind::master_equation, "the master-equation reader");
  if (h5::read_int64_attribute(root, "complete") != 1)
    throw std::runtime_error(path + ": incomplete master-equation file");
  MasterEquationRecord r;
  r.granwave_version = h5::read_string_attribute(root, "granwave_version");
  const h5::Group g = h5::open_group(root, "master_equation");
  r.bands = h5::read_int64_attribute(g.get(), "bands");
  r.c_hat = h5::read_double_attribute(g.get(), "c_hat");
  r.modes = h5::read_int64_array_attribute(g.get(), "modes");
  r.rates = h5::read_string_attribute(g.get(), "rates");
  r.method = h5::read_string_attribute(g.get(), "method");
  r.time = h5::read_dataset<double>(g.get(), "time");
  r.tau = h5::read_dataset<double>(g.get(), "tau");
  std::vector<hsize_t> dims;
  r.q = h5::read_dataset<double>(g.get(), "q", &dims);
  if (dims.size() != 2 || dims[0] != r.time.size() || dims[1] != static_cast<hsize_t>(r.bands) ||
      r.tau.size() != r.time.size())
    throw std::runtime_error(path + ": /master_equation/q is not [samples x bands]");
  return r;
}

MasterEquationRecord read_master_equation_file(const std::string& path) {
  return read_or_refuse(path, [&] { return read_master_equation_file_unguarded(path); });
}

}  // namespace granwave
