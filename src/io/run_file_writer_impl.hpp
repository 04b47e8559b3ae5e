#pragma once
// RunFileWriter's state, shared by run_file_writer.cpp (new files) and run_file_reopen.cpp
// (continuing an existing file), which must leave it exactly as an uninterrupted writer
// would have. Private to the io layer.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/run_file.hpp"
#include "xdmf.hpp"

namespace granwave {

struct RunFileWriter::Impl {
  std::string path;
  h5::File file;  // before the datasets: destroyed after them, since they live in it
  SignalLayout layout;
  h5::Dataset time;
  std::vector<h5::Dataset> layer_fields;
  std::vector<h5::Dataset> global_fields;
  hsize_t samples = 0;
  std::vector<io_detail::XdmfSnapshotEntry> snapshots;
  bool finished = false;

  void require_open() const {
    if (finished) throw std::logic_error(path + ": the run file was already finished");
  }
  void flush() { h5::check_status(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), file.get(), "flush"); }
  void create_signals();
  // For reopen (run_file_reopen.cpp). Both only read the file and fill in the state: the
  // signal layout and series, checked to hold `keep` samples; the entries of snapshots
  // 0..keep-1, checked to exist, returning the names of the later ones to delete.
  void open_signals(hsize_t keep);
  std::vector<std::string> find_snapshots(int keep);
};

}  // namespace granwave
