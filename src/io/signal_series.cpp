#include "granwave/io/signal_series.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "granwave/io/hdf5_io.hpp"
#include "run_file_layout.hpp"

namespace granwave {

SharedFileAccess::SharedFileAccess(std::int64_t file_access, std::int64_t transfer, bool root)
    : file_access_(file_access), transfer_(transfer), root_(root) {}

SharedFileAccess::~SharedFileAccess() {
  if (transfer_ >= 0) H5Pclose(transfer_);
  if (file_access_ >= 0) H5Pclose(file_access_);
}

struct SignalSeriesWriter::Impl {
  std::string path;
  h5::File file;  // before the datasets: destroyed after them
  std::vector<h5::Dataset> layer_fields, global_fields;
  h5::Dataset time;
  hsize_t samples = 0, layers = 0;
  hsize_t first_layer = 0, layer_count = 0;
  hid_t transfer = H5P_DEFAULT;
  bool root = true;

  h5::Dataset open_series(hid_t parent, const std::string& name, bool two_d) {
    h5::Dataset d(h5::check_id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), parent,
                               "open signal '" + name + "'"));
    const std::vector<hsize_t> dims = h5::dataset_dims(d.get());
    const bool shape_ok = two_d ? dims.size() == 2 && dims[1] == layers : dims.size() == 1;
    if (!shape_ok || dims[0] != samples)
      throw std::runtime_error(h5::describe_location(d.get()) + ": expected " +
                               std::to_string(samples) +
                               " samples in the signal layout of this run file");
    return d;
  }

  // Collective with the MPI-IO driver: every process grows every series alike.
  void extend(hid_t dataset, hsize_t rows) {
    const hsize_t dims[2] = {rows, layers};  // a 1-D series reads the first only
    h5::check_status(H5Dset_extent(dataset, dims), dataset, "extend along time");
  }

  // Writes `values` (memory shape memory_dims, the block at memory_start of size count) to
  // the block at file_start of size count; `active` false selects nothing on both sides.
  void write_block(hid_t dataset, const hsize_t* file_start, const hsize_t* count, int memory_rank,
                   const hsize_t* memory_dims, const hsize_t* memory_start,
                   const hsize_t* memory_count, const double* values, bool active) {
    h5::Dataspace file_space(h5::check_id(H5Dget_space(dataset), dataset, "get the dataspace"));
    h5::Dataspace memory_space(h5::check_id(H5Screate_simple(memory_rank, memory_dims, nullptr),
                                            dataset, "create the memory dataspace"));
    if (active) {
      h5::check_status(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, file_start, nullptr,
                                           count, nullptr),
                       dataset, "select the samples' rows");
      h5::check_status(H5Sselect_hyperslab(memory_space.get(), H5S_SELECT_SET, memory_start,
                                           nullptr, memory_count, nullptr),
                       dataset, "select the samples in memory");
    } else {
      h5::check_status(H5Sselect_none(file_space.get()), dataset, "select nothing");
      h5::check_status(H5Sselect_none(memory_space.get()), dataset, "select nothing");
    }
    // A process that writes nothing still takes part (collective transfers), and HDF5
    // wants a buffer even then.
    static const double nothing = 0.0;
    h5::check_status(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(),
                              transfer, values ? values : &nothing),
                     dataset, "write samples");
  }
};

SignalSeriesWriter::SignalSeriesWriter(const std::string& path, std::int64_t samples,
                                       int first_layer, int layer_count,
                                       const SharedFileAccess* shared)
    : impl_(std::make_unique<Impl>()) {
  Impl& impl = *impl_;
  impl.path = path;
  impl.samples = static_cast<hsize_t>(samples);
  impl.first_layer = static_cast<hsize_t>(first_layer);
  impl.layer_count = static_cast<hsize_t>(layer_count);
  impl.root = shared == nullptr || shared->root();
  impl.transfer = shared ? shared->transfer() : H5P_DEFAULT;
  const h5::ScopedErrorSilence silence;
  if (shared) {
    impl.file = h5::File(H5Fopen(path.c_str(), H5F_ACC_RDWR, shared->file_access()));
    if (!impl.file) h5::throw_error(path, "open the run file from every process");
  } else {
    impl.file = h5::open_file(path, H5F_ACC_RDWR);
  }
  h5::Group signals = h5::open_group(impl.file.get(), "signals");
  const hid_t s = signals.get();
  const auto names = [&](const char* attribute) {
    if (!h5::has_attribute(s, attribute))
      throw std::runtime_error(h5::describe_location(s) + ": no attribute '" + attribute +
                               "': not a run file of this writer");
    return io_detail::split_field_names(h5::read_string_attribute(s, attribute));
  };
  const std::vector<std::string> layer_names = names("layer_fields");
  const std::vector<std::string> global_names = names("global_fields");
  {
    h5::Dataset layer_z(
        h5::check_id(H5Dopen2(s, "layer_z", H5P_DEFAULT), s, "open signal 'layer_z'"));
    impl.layers = h5::dataset_dims(layer_z.get()).at(0);
  }
  if (impl.layers == 0 || impl.first_layer + impl.layer_count > impl.layers)
    throw std::invalid_argument(path + ": layers " + std::to_string(first_layer) + " + " +
                                std::to_string(layer_count) + " are not in the run file's " +
                                std::to_string(impl.layers));
  impl.time = impl.open_series(s, "time", false);
  for (const std::string& name : layer_names)
    impl.layer_fields.push_back(impl.open_series(s, name, true));
  if (!global_names.empty()) {
    h5::Group global = h5::open_group(s, "global");
    for (const std::string& name : global_names)
      impl.global_fields.push_back(impl.open_series(global.get(), name, false));
  }
}

SignalSeriesWriter::~SignalSeriesWriter() {
  const h5::ScopedErrorSilence silence;
  impl_.reset();
}

int SignalSeriesWriter::layer_fields() const {
  return static_cast<int>(impl_->layer_fields.size());
}
int SignalSeriesWriter::global_fields() const {
  return static_cast<int>(impl_->global_fields.size());
}
std::int64_t SignalSeriesWriter::samples() const {
  return static_cast<std::int64_t>(impl_->samples);
}

std::int64_t SignalSeriesWriter::file_id() const { return impl_->file.get(); }
std::int64_t SignalSeriesWriter::transfer() const { return impl_->transfer; }

void SignalSeriesWriter::append(int count, std::span<const double> time,
                                std::span<const double> layers, std::span<const double> globals) {
  Impl& impl = *impl_;
  if (!impl.file) throw std::logic_error(impl.path + ": the signal series were closed");
  const hsize_t k = static_cast<hsize_t>(count);
  const hsize_t fields = impl.layer_fields.size(), n_globals = impl.global_fields.size();
  if (layers.size() != k * fields * impl.layer_count ||
      (impl.root && (time.size() != k || globals.size() != k * n_globals)))
    throw std::invalid_argument(impl.path + ": " + std::to_string(count) +
                                " samples of a layout other than the run file's");
  if (count == 0) return;
  const h5::ScopedErrorSilence silence;
  const hsize_t rows = impl.samples + k;
  const bool has_layers = impl.layer_count > 0;
  for (hsize_t f = 0; f < fields; ++f) {
    const hid_t d = impl.layer_fields[f].get();
    impl.extend(d, rows);
    const hsize_t file_start[2] = {impl.samples, impl.first_layer};
    const hsize_t block[2] = {k, impl.layer_count};
    const hsize_t memory_dims[3] = {k, fields, std::max<hsize_t>(impl.layer_count, 1)};
    const hsize_t memory_start[3] = {0, f, 0};
    const hsize_t memory_count[3] = {k, 1, impl.layer_count};
    impl.write_block(d, file_start, block, 3, memory_dims, memory_start, memory_count,
                     layers.data(), has_layers);
  }
  const hsize_t start = impl.samples, zero = 0;
  impl.extend(impl.time.get(), rows);
  impl.write_block(impl.time.get(), &start, &k, 1, &k, &zero, &k, time.data(), impl.root);
  for (hsize_t g = 0; g < n_globals; ++g) {
    const hid_t d = impl.global_fields[g].get();
    impl.extend(d, rows);
    const hsize_t memory_dims[2] = {k, n_globals};
    const hsize_t memory_start[2] = {0, g};
    const hsize_t memory_count[2] = {k, 1};
    impl.write_block(d, &start, &k, 2, memory_dims, memory_start, memory_count, globals.data(),
                     impl.root);
  }
  impl.samples = rows;
}

void SignalSeriesWriter::flush() {
  Impl& impl = *impl_;
  const h5::ScopedErrorSilence silence;
  h5::check_status(H5Fflush(impl.file.get(), H5F_SCOPE_GLOBAL), impl.file.get(), "flush");
}

void SignalSeriesWriter::close() {
  Impl& impl = *impl_;
  const h5::ScopedErrorSilence silence;
  impl.time.reset();
  impl.layer_fields.clear();
  impl.global_fields.clear();
  if (impl.file.close() < 0) h5::throw_error(impl.path, "close the run file");
}

}  // namespace granwave
