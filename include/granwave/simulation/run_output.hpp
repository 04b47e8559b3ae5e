#pragma once
// The run file of Simulation::run as a job writes it. One process: rank 0's RunFileWriter
// (sec2 driver) holds the file throughout. Several ranks: the /signals series are written
// collectively with parallel HDF5 (SignalSeriesWriter on collective_file_access), every
// rank its own layers, so nothing on the per-sample path grows with the bar on one rank.
// The parts that grow with the particle count (packing, contacts, snapshots, checkpoint)
// are written the same way, into the shared file, every rank its own rows (write_together),
// so that no rank gathers the bar; rank 0 alone keeps the snapshots' XDMF sidecar (text).
// The root-only parts (relaxation record, perf, `complete`) are written by rank 0's RunFileWriter
// between collective phases: the ranks close the shared file, rank 0 reopens it alone
// (RunFileWriter::reopen with everything written so far kept), writes, closes, and the ranks open
// it together again. Those are rare (at the start and the end). Every call is collective.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "granwave/domain/communicator.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/io/signal_series.hpp"
#include "granwave/simulation/sample_buffer.hpp"

namespace granwave {

class RunOutput {
 public:
  using RootWrite = std::function<void(RunFileWriter&)>;
  // Gets the open file and the transfer list (HDF5 identifiers as integers).
  using SharedWrite = std::function<void(std::int64_t file, std::int64_t transfer)>;

  RunOutput(std::string path, Communicator& communicator, int n_layers);
  ~RunOutput();

  // A new run file: rank 0 creates it, then `root_write` adds the root-only data.
  void create(const RunFileHeader& header, const SignalLayout& layout, const RootWrite& root_write);
  // Continues the run file of a checkpoint that recorded `samples` and `snapshots`.
  void reopen(std::int64_t samples, std::int64_t snapshots, const RunFileHeader& header);

  // Writes the buffered samples and empties the buffer; `to_disk` also flushes HDF5's
  // buffers to the file (at least once a second, so that a crash loses little).
  void write_samples(SampleBuffer& buffer, bool to_disk);
  // Each rank's rows when shared(), else complete on rank 0.
  void write_snapshot(const SnapshotRecord& snapshot);
  // Root-only data: `write` runs on rank 0 with the run file's writer.
  void on_root(const RootWrite& write);
  // Whether the ranks write one shared file: then the records handed to write_together
  // hold each rank's rows (arrange_rows), else rank 0's hold them all.
  bool shared() const { return shared_ != nullptr; }
  // Data every rank holds its rows of: `write` runs on every rank with the shared file
  // (several ranks) or on rank 0 with its writer's file (one process), then the file is
  // flushed.
  void write_together(const SharedWrite& write);
  // Sets complete = 1 after `last` (root-only, e.g. /perf) and closes the file.
  void finish(const RootWrite& last);
  // Closes the file after `last` (root-only) with complete = 0: a run that was stopped.
  void abandon(const RootWrite& last);

 private:
  void open_series();
  void close_series();
  void open_root();
  void close_root();

  std::string path_;
  Communicator& comm_;
  int n_layers_;
  std::unique_ptr<SharedFileAccess> shared_;  // null: one process
  std::unique_ptr<RunFileWriter> root_;       // rank 0, while it holds the file
  std::unique_ptr<SignalSeriesWriter> series_;
  std::int64_t samples_ = 0, snapshots_ = 0;  // in the file
  std::vector<SnapshotEntry> snapshot_list_;  // rank 0, of a shared file: for the sidecar
};

}  // namespace granwave
