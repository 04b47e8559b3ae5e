// RunFileWriter::reopen: continuing a run file after a restart (see run_file.hpp). The state
// it rebuilds is exactly what an uninterrupted writer would hold after `keep_samples`
// samples and `keep_snapshots` snapshots, so that the continued file cannot be told apart
// from one written in a single run.
#include <charconv>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "granwave/io/file_error.hpp"
#include "granwave/io/file_kind.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/run_file.hpp"
#include "run_file_layout.hpp"
#include "run_file_writer_impl.hpp"
#include "xdmf.hpp"

namespace granwave {
namespace {

// The index of a snapshot group, or -1 for a name this writer would not have made.
int snapshot_index(const std::string& name) {
  int index = -1;
  const char* end = name.data() + name.size();
  const auto [stop, error] = std::from_chars(name.data(), end, index);
  if (error != std::errc() || stop != end || index < 0) return -1;
  return io_detail::snapshot_group_name(index) == name ? index : -1;
}

// Opens a time series and checks that it has at least `rows` samples. A crash in the
// middle of an append_sample can leave the series with different lengths, so each one is
// checked on its own. `row_length` is 0 for 1-D series.
h5::Dataset open_series(hid_t parent, const std::string& name, hsize_t rows, hsize_t row_length) {
  h5::Dataset dataset(h5::check_id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), parent,
                                   "open signal '" + name + "'"));
  const std::vector<hsize_t> dims = h5::dataset_dims(dataset.get());
  const bool shape_ok =
      row_length == 0 ? dims.size() == 1 : dims.size() == 2 && dims[1] == row_length;
  if (!shape_ok) {
    throw std::runtime_error(h5::describe_location(dataset.get()) +
                             ": has a shape that does not match the signal layout");
  }
  // Cutting back and appending need chunked storage of unlimited length, as the writer makes.
  const h5::Dataspace space(H5Dget_space(dataset.get()));
  std::vector<hsize_t> current(dims.size()), longest(dims.size());
  if (!space || H5Sget_simple_extent_dims(space.get(), current.data(), longest.data()) < 0 ||
      longest[0] != H5S_UNLIMITED)
    throw std::runtime_error(h5::describe_location(dataset.get()) +
                             ": cannot be continued: it is not stored with an unlimited length");
  if (dims[0] < rows) {
    throw std::runtime_error(h5::describe_location(dataset.get()) + ": has " +
                             std::to_string(dims[0]) + " samples, fewer than the " +
                             std::to_string(rows) + " to keep");
  }
  return dataset;
}

void cut_series(hid_t dataset, hsize_t rows) {
  std::vector<hsize_t> dims = h5::dataset_dims(dataset);
  dims[0] = rows;
  h5::check_status(H5Dset_extent(dataset, dims.data()), dataset,
                   "cut back to " + std::to_string(rows) + " samples");
}

std::vector<std::string> required_field_list(hid_t signals, const char* attribute) {
  if (!h5::has_attribute(signals, attribute)) {
    throw std::runtime_error(h5::describe_location(signals) + ": no attribute '" + attribute +
                             "': not a run file of this writer, cannot continue it");
  }
  return io_detail::split_field_names(h5::read_string_attribute(signals, attribute));
}

}  // namespace

// Fills in the layout and the open series; the file is not changed yet.
void RunFileWriter::Impl::open_signals(hsize_t keep) {
  Impl& impl = *this;
  h5::Group signals = h5::open_group(impl.file.get(), "signals");
  const hid_t s = signals.get();
  impl.layout.layer_fields = required_field_list(s, "layer_fields");
  impl.layout.global_fields = required_field_list(s, "global_fields");
  impl.layout.layer_z = h5::read_dataset<double>(s, "layer_z");
  const hsize_t layers = impl.layout.layer_z.size();

  impl.time = open_series(s, "time", keep, 0);
  for (const std::string& name : impl.layout.layer_fields) {
    // Without layers the writer made these 1-D (a zero row length means 1-D to
    // create_growing_dataset), which open_series's row_length 0 expects too.
    impl.layer_fields.push_back(open_series(s, name, keep, layers));
  }
  if (!impl.layout.global_fields.empty()) {
    h5::Group global = h5::open_group(s, "global");
    for (const std::string& name : impl.layout.global_fields) {
      impl.global_fields.push_back(open_series(global.get(), name, keep, 0));
    }
  }
  impl.samples = keep;
}

// Fills in the kept snapshots' entries; returns the names of the groups
// to delete. The file is not changed yet.
std::vector<std::string> RunFileWriter::Impl::find_snapshots(int keep) {
  Impl& impl = *this;
  const hid_t root = impl.file.get();
  const bool any = h5::has_link(root, "snapshots");
  std::vector<std::string> doomed;
  std::vector<bool> present(static_cast<std::size_t>(keep), false);
  h5::Group snapshots;
  if (any) {
    snapshots = h5::open_group(root, "snapshots");
    for (const std::string& name : h5::link_names(snapshots.get())) {
      const int index = snapshot_index(name);
      if (index < 0) continue;  // not ours: leave it alone
      if (index < keep) {
        present[static_cast<std::size_t>(index)] = true;
      } else {
        doomed.push_back(name);
      }
    }
  }
  for (int index = 0; index < keep; ++index) {
    const std::string name = io_detail::snapshot_group_name(index);
    if (!present[static_cast<std::size_t>(index)]) {
      throw std::runtime_error(impl.path + ": snapshot " + name + " is missing, cannot keep " +
                               std::to_string(keep) + " snapshots");
    }
    h5::Group group = h5::open_group(snapshots.get(), name);
    h5::Dataset ids(
        h5::check_id(H5Dopen2(group.get(), "id", H5P_DEFAULT), group.get(), "open dataset 'id'"));
    const std::vector<hsize_t> dims = h5::dataset_dims(ids.get());
    const auto particles = static_cast<std::int64_t>(dims.empty() ? 0 : dims[0]);
    impl.snapshots.push_back({index, h5::read_double_attribute(group.get(), "time"), particles});
  }
  return doomed;
}

std::unique_ptr<RunFileWriter> RunFileWriter::reopen(const std::string& path,
                                                     std::int64_t keep_samples,
                                                     std::int64_t keep_snapshots) {
  if (keep_samples < 0 || keep_snapshots < 0 || keep_snapshots > std::numeric_limits<int>::max()) {
    throw std::invalid_argument(path + ": cannot keep " + std::to_string(keep_samples) +
                                " samples and " + std::to_string(keep_snapshots) + " snapshots");
  }
  std::unique_ptr<RunFileWriter> writer(new RunFileWriter());
  Impl& impl = *writer->impl_;
  impl.path = path;
  const h5::ScopedErrorSilence silence;
  impl.file = h5::open_file(path, H5F_ACC_RDWR);
  const hid_t root = impl.file.get();
  // Everything is checked before anything changes, so a refused reopen leaves the file as
  // it was.
  require_file_kind(root, path, file_kind::run, "`granwave run --resume`");
  // What the checks find wrong is the file's fault: a FileError (exit 2), not a failure.
  const std::vector<std::string> doomed = read_or_refuse(path, [&] {
    impl.open_signals(static_cast<hsize_t>(keep_samples));
    return impl.find_snapshots(static_cast<int>(keep_snapshots));
  });

  // First of the changes, so that a crash while the file is being cut back (or before the
  // continued run finishes) leaves it visibly incomplete.
  h5::write_int_attribute(root, "complete", 0);
  if (!h5::has_attribute(root, "kind")) write_file_kind(root, file_kind::run);  // older build
  impl.flush();
  cut_series(impl.time.get(), impl.samples);
  for (const h5::Dataset& dataset : impl.layer_fields) cut_series(dataset.get(), impl.samples);
  for (const h5::Dataset& dataset : impl.global_fields) cut_series(dataset.get(), impl.samples);
  if (!doomed.empty()) {
    h5::Group snapshots = h5::open_group(root, "snapshots");
    for (const std::string& name : doomed) {
      // Deleting the link frees the group; a connectivity dataset it shares with a kept
      // snapshot survives through the kept snapshot's hard link.
      h5::check_status(H5Ldelete(snapshots.get(), name.c_str(), H5P_DEFAULT), snapshots.get(),
                       "delete snapshot " + name);
    }
  }
  // The first run's performance figures do not describe the continued file.
  if (h5::has_link(root, "perf")) {
    h5::check_status(H5Ldelete(root, "perf", H5P_DEFAULT), root, "delete /perf");
  }
  impl.flush();
  io_detail::write_xdmf_sidecar(path, impl.snapshots);
  return writer;
}

}  // namespace granwave
