// RunFileWriter: the HDF5 run file of shared/spec/interfaces.md ("Run file"), written by one
// process with the serial (sec2) driver.
#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "granwave/io/file_kind.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/packing_groups.hpp"
#include "granwave/io/run_file.hpp"
#include "perf_timing.hpp"
#include "run_file_layout.hpp"
#include "run_file_writer_impl.hpp"
#include "xdmf.hpp"

namespace granwave {
using io_detail::write_attribute_units;
using io_detail::write_units;

namespace {

void check_field_names(const std::string& path, const std::vector<std::string>& names) {
  for (auto it = names.begin(); it != names.end(); ++it) {
    if (!io_detail::is_valid_field_name(*it) || std::find(names.begin(), it, *it) != it) {
      throw std::invalid_argument(path + ": invalid or repeated signal field name '" + *it + "'");
    }
  }
}

}  // namespace

RunFileWriter::RunFileWriter(const std::string& path, const RunFileHeader& header,
                             const SignalLayout& layout)
    : impl_(std::make_unique<Impl>()) {
  check_field_names(path, layout.layer_fields);
  check_field_names(path, layout.global_fields);
  impl_->path = path;
  impl_->layout = layout;

  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) {
    std::error_code error;
    std::filesystem::create_directories(parent, error);
    if (error) {
      throw std::runtime_error(path + ": failed to create the directory " + parent.string() + ": " +
                               error.message());
    }
  }

  const h5::ScopedErrorSilence silence;
  // One writing process: the plain POSIX driver even though the library is the MPI build
  // (as in h5::open_file, which reopen() and the readers use). The file format stays at the
  // library's default (earliest) version on purpose: newer superblocks mark a file as open
  // for writing, and a run that crashed would then leave a file that HDF5 refuses to open
  // until `h5clear -s` is run on it.
  h5::PropertyList access(H5Pcreate(H5P_FILE_ACCESS));
  if (!access || H5Pset_fapl_sec2(access.get()) < 0) {
    h5::throw_error(path, "set up the file access properties");
  }
  impl_->file = h5::File(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()));
  if (!impl_->file) h5::throw_error(path, "create the run file");

  const hid_t root = impl_->file.get();
  h5::write_string_attribute(root, "granwave_version", header.granwave_version);
  h5::write_string_attribute(root, "input", header.input_toml);
  h5::write_int_attribute(root, "mpi_ranks", header.mpi_ranks);
  write_file_kind(root, file_kind::run);
  h5::write_int_attribute(root, "complete", 0);
  impl_->create_signals();
  impl_->flush();
}

// For reopen(), which fills the state in from an existing file.
RunFileWriter::RunFileWriter() : impl_(std::make_unique<Impl>()) {}

RunFileWriter::~RunFileWriter() {
  // Closing without finish() keeps complete = 0; close errors cannot be reported here.
  const h5::ScopedErrorSilence silence;
  impl_.reset();
}

void RunFileWriter::append_sample(double time, std::span<const double> layer_values,
                                  std::span<const double> global_values) {
  append_samples(std::span<const double>(&time, 1), layer_values, global_values);
}

void RunFileWriter::append_samples(std::span<const double> times,
                                   std::span<const double> layer_values,
                                   std::span<const double> global_values) {
  Impl& impl = *impl_;
  impl.require_open();
  const std::size_t layers = impl.layout.layer_z.size(), samples = times.size();
  const std::size_t per_sample = impl.layer_fields.size() * layers;
  const std::size_t globals = impl.global_fields.size();
  if (layer_values.size() != samples * per_sample || global_values.size() != samples * globals) {
    throw std::invalid_argument(
        impl.path + ": append_samples got " + std::to_string(layer_values.size()) +
        " layer values and " + std::to_string(global_values.size()) + " global values for " +
        std::to_string(samples) + " samples, which do not match the signal layout");
  }
  if (samples == 0) return;
  const h5::ScopedErrorSilence silence;
  const hsize_t row = impl.samples;
  h5::append_rows(impl.time.get(), row, samples, times, 1);
  for (std::size_t f = 0; f < impl.layer_fields.size(); ++f)
    h5::append_rows(impl.layer_fields[f].get(), row, samples, layer_values.subspan(f * layers),
                    per_sample);
  for (std::size_t g = 0; g < globals; ++g)
    h5::append_rows(impl.global_fields[g].get(), row, samples, global_values.subspan(g), globals);
  impl.samples = row + samples;
}

void RunFileWriter::write_packing(const PackingRecord& packing) {
  impl_->require_open();
  write_packing_group(impl_->file.get(), H5P_DEFAULT, packing);
  impl_->flush();
}

void RunFileWriter::write_contacts(const ContactNetworkRecord& contacts) {
  impl_->require_open();
  write_contacts_group(impl_->file.get(), H5P_DEFAULT, contacts);
  impl_->flush();
}

void RunFileWriter::write_snapshot(const SnapshotRecord& snapshot) {
  Impl& impl = *impl_;
  impl.require_open();
  const int index = static_cast<int>(impl.snapshots.size());
  write_snapshot_group(impl.file.get(), H5P_DEFAULT, index, snapshot);
  impl.flush();
  impl.snapshots.push_back({index, snapshot.time, static_cast<std::int64_t>(snapshot.id.size())});
  io_detail::write_xdmf_sidecar(impl.path, impl.snapshots);
}

const std::vector<SnapshotEntry>& RunFileWriter::snapshots() const { return impl_->snapshots; }

void RunFileWriter::write_snapshot_sidecar(const std::string& path,
                                           std::span<const SnapshotEntry> snapshots) {
  io_detail::write_xdmf_sidecar(path, snapshots);
}

void RunFileWriter::flush() {
  impl_->require_open();
  impl_->flush();
}

void RunFileWriter::update_header(const RunFileHeader& header) {
  impl_->require_open();
  const hid_t root = impl_->file.get();
  h5::write_string_attribute(root, "granwave_version", header.granwave_version);
  h5::write_string_attribute(root, "input", header.input_toml);
  h5::write_int_attribute(root, "mpi_ranks", header.mpi_ranks);
  impl_->flush();
}

void RunFileWriter::write_perf(const PerfRecord& perf) {
  Impl& impl = *impl_;
  impl.require_open();
  const h5::ScopedErrorSilence silence;
  h5::Group group = h5::open_or_create_group(impl.file.get(), "perf");
  h5::write_int64_attribute(group.get(), "steps", perf.steps);
  h5::write_int64_attribute(group.get(), "particles", perf.particles);
  h5::write_double_attribute(group.get(), "wall_seconds", perf.wall_seconds);
  h5::write_double_attribute(group.get(), "particle_steps_per_second",
                             perf.particle_steps_per_second);
  write_attribute_units(group.get(), "wall_seconds", "s");
  write_attribute_units(group.get(), "particle_steps_per_second", "1/s");
  if (!perf.simd_target.empty())
    h5::write_string_attribute(group.get(), "simd_target", perf.simd_target);
  if (!perf.timing.empty()) write_perf_timing(group.get(), perf.timing);
  if (!perf.communication.traffic.empty())
    write_perf_communication(group.get(), perf.communication);
  impl.flush();
}

static_assert(sizeof(hid_t) == sizeof(std::int64_t), "hid_t is int64_t in HDF5 >= 1.10");

std::int64_t RunFileWriter::file_id() const {
  impl_->require_open();
  return impl_->file.get();
}

void RunFileWriter::finish() {
  Impl& impl = *impl_;
  if (impl.finished) return;  // finishing twice is harmless
  const h5::ScopedErrorSilence silence;
  h5::write_int_attribute(impl.file.get(), "complete", 1);
  impl.flush();
  impl.time.reset();
  impl.layer_fields.clear();
  impl.global_fields.clear();
  impl.finished = true;
  if (impl.file.close() < 0) h5::throw_error(impl.path, "close the run file");
}

}  // namespace granwave
