// The small part of a run file a resume reads (see granwave/io/run_file_summary.hpp).
#include "granwave/io/run_file_summary.hpp"

#include "granwave/io/file_error.hpp"
#include "granwave/io/file_kind.hpp"
#include "granwave/io/hdf5_io.hpp"

namespace granwave {

RunFileSummary read_run_file_summary(const std::string& path) {
  return read_or_refuse(path, [&] {
    const h5::ScopedErrorSilence silence;
    const h5::File file = h5::open_file(path, H5F_ACC_RDONLY);
    const hid_t root = file.get();
    require_file_kind(root, path, file_kind::run, "`granwave run --resume`");
    RunFileSummary summary;
    summary.input_toml = h5::read_string_attribute(root, "input");
    if (h5::has_link(root, "signals")) {
      const h5::Group signals = h5::open_group(root, "signals");
      if (h5::has_link(signals.get(), "time")) {
        const h5::Dataset time(h5::check_id(H5Dopen2(signals.get(), "time", H5P_DEFAULT),
                                            signals.get(), "open dataset 'time'"));
        const std::vector<hsize_t> dims = h5::dataset_dims(time.get());
        if (dims.size() != 1) throw FileError(path, "/signals/time", "is not one-dimensional");
        summary.signal_rows = static_cast<std::int64_t>(dims[0]);
      }
    }
    if (h5::has_link(root, "snapshots")) {
      const h5::Group snapshots = h5::open_group(root, "snapshots");
      summary.snapshots = static_cast<std::int64_t>(h5::link_names(snapshots.get()).size());
    }
    if (h5::has_link(root, "packing")) {
      const h5::Group packing = h5::open_group(root, "packing");
      summary.has_packing_ids = h5::has_link(packing.get(), "id");
    }
    return summary;
  });
}

}  // namespace granwave
