#pragma once
// Appending batches of samples to the /signals time series of a run file that
// RunFileWriter made (interfaces.md "Run file"), each process writing its own range of
// layers. With a SharedFileAccess (made by the parallel-I/O layer: the MPI-IO driver and
// collective transfers) all processes of a job open the file together and every call is
// collective, with the same arguments on every process: the datasets grow by the same rows
// everywhere, each process writes its layers' hyperslab, and the root process writes the
// time and global series while the others select nothing. Without one, a single process
// opens the file with the sec2 driver (unit tests, and the same code path in one process).
//
// The writer itself touches only the series. The groups that grow with the particle count
// (/packing, /packing/contacts, /checkpoint) are written into its open file by every
// process together (file_id, transfer; granwave/io/packing_groups.hpp, write_checkpoint_into);
// the rest (snapshots, perf, the `complete` attribute) stays RunFileWriter's, which must not
// have the file open at the same time.
#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace granwave {

// HDF5 property lists for opening one file from every process of a job, owned (and closed)
// here. The HDF5 identifiers are kept as their integer type so that includers need not see
// hdf5.h, let alone mpi.h.
class SharedFileAccess {
 public:
  SharedFileAccess(std::int64_t file_access, std::int64_t transfer, bool root);
  ~SharedFileAccess();
  SharedFileAccess(const SharedFileAccess&) = delete;
  SharedFileAccess& operator=(const SharedFileAccess&) = delete;
  std::int64_t file_access() const { return file_access_; }  // H5P_FILE_ACCESS list
  std::int64_t transfer() const { return transfer_; }        // H5P_DATASET_XFER list
  bool root() const { return root_; }                        // writes time and globals

 private:
  std::int64_t file_access_, transfer_;
  bool root_;
};

class SignalSeriesWriter {
 public:
  // Opens the run file read-write. Every series must hold exactly `samples` rows (a file
  // RunFileWriter closed after that many samples). This process writes layers
  // [first_layer, first_layer + layer_count). `shared` (may be null) must outlive this.
  // Throws std::runtime_error naming the file if it is not such a run file.
  SignalSeriesWriter(const std::string& path, std::int64_t samples, int first_layer,
                     int layer_count, const SharedFileAccess* shared);
  ~SignalSeriesWriter();
  SignalSeriesWriter(const SignalSeriesWriter&) = delete;
  SignalSeriesWriter& operator=(const SignalSeriesWriter&) = delete;

  int layer_fields() const;
  int global_fields() const;
  std::int64_t samples() const;
  // The open file and the transfer list of its writes (collective with a SharedFileAccess),
  // for groups that every process writes its rows of; stay owned here.
  std::int64_t file_id() const;
  std::int64_t transfer() const;

  // Appends `count` samples: time [count]; layers [count][layer fields][layer_count] (this
  // process's layers, field-major per sample); globals [count][global fields]. Time and
  // globals are written by the root process only (ignored elsewhere).
  void append(int count, std::span<const double> time, std::span<const double> layers,
              std::span<const double> globals);
  // Writes HDF5's buffers to the file (H5Fflush).
  void flush();
  // Closes the file, reporting a failure (the destructor closes silently).
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace granwave
