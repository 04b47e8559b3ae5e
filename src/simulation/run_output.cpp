#include "granwave/simulation/run_output.hpp"

#include <span>

#include "granwave/domain/debug_jitter.hpp"
#include "granwave/domain/layer_reducer.hpp"
#include "granwave/io/packing_groups.hpp"
#include "granwave/parallel_io/collective_file_access.hpp"

namespace granwave {

namespace {
// All ranks wait here (an integer reduction), so that the shared file is opened only after
// rank 0 closed it and rank 0 reopens it only after every rank closed it.
void barrier(Communicator& comm) {
  std::int64_t nothing = 0;
  comm.sum_all(std::span<std::int64_t>(&nothing, 1));
}
}  // namespace

RunOutput::RunOutput(std::string path, Communicator& communicator, int n_layers)
    : path_(std::move(path)),
      comm_(communicator),
      n_layers_(n_layers),
      shared_(collective_file_access(communicator)) {}

RunOutput::~RunOutput() {
  // Still open only when a failure unwinds past the run: closing the shared file is
  // collective and would wait for ranks that may never come (the driver aborts the job
  // instead), so it is left to the abort. The file keeps complete = 0 either way.
  if (shared_ && series_) (void)series_.release();
}

void RunOutput::create(const RunFileHeader& header, const SignalLayout& layout,
                       const RootWrite& root_write) {
  if (comm_.rank() == 0) {
    root_ = std::make_unique<RunFileWriter>(path_, header, layout);
    root_write(*root_);
  }
  if (shared_) {
    close_root();
    open_series();
  }
}

void RunOutput::reopen(std::int64_t samples, std::int64_t snapshots, const RunFileHeader& header) {
  samples_ = samples;
  snapshots_ = snapshots;
  if (comm_.rank() == 0) {
    root_ = RunFileWriter::reopen(path_, samples, snapshots);
    root_->update_header(header);
    snapshot_list_ = root_->snapshots();
  }
  if (shared_) {
    close_root();
    open_series();
  }
}

void RunOutput::open_series() {
  barrier(comm_);
  const LayerRange home = home_layers(comm_, n_layers_);
  debug_jitter();  // opening the shared file is collective
  series_ = std::make_unique<SignalSeriesWriter>(path_, samples_, home.first, home.count(),
                                                 shared_.get());
}

void RunOutput::close_series() {
  if (!series_) return;
  debug_jitter();
  series_->close();
  series_.reset();
  barrier(comm_);
}

void RunOutput::open_root() {
  close_series();
  if (comm_.rank() == 0 && !root_) root_ = RunFileWriter::reopen(path_, samples_, snapshots_);
}

void RunOutput::close_root() {
  if (root_) root_.reset();  // closes without touching `complete`
}

void RunOutput::write_samples(SampleBuffer& buffer, bool to_disk) {
  const int count = buffer.size();
  if (count == 0) return;
  if (series_) {
    // Collective writes (and flush): every rank must come here at the same samples.
    debug_jitter();
    series_->append(count, buffer.times(), buffer.layers(), buffer.globals());
    debug_jitter();
    if (to_disk) series_->flush();
    buffer.clear();
  } else {
    // One process: the buffer's layers are all layers.
    buffer.flush(comm_, root_.get());
    if (to_disk && root_) root_->flush();
  }
  samples_ += count;
}

void RunOutput::on_root(const RootWrite& write) {
  if (shared_) open_root();
  if (root_) write(*root_);
  if (shared_) {
    close_root();
    open_series();
  }
}

void RunOutput::write_together(const SharedWrite& write) {
  if (!shared_) {
    on_root([&](RunFileWriter& writer) {
      write(writer.file_id(), 0 /* H5P_DEFAULT */);
      writer.flush();
    });
    return;
  }
  debug_jitter();  // every call below is collective
  write(series_->file_id(), series_->transfer());
  series_->flush();
}

void RunOutput::write_snapshot(const SnapshotRecord& snapshot) {
  if (!shared_) {
    on_root([&](RunFileWriter& writer) { writer.write_snapshot(snapshot); });
    ++snapshots_;
    return;
  }
  // Every rank its rows; rank 0 lists the snapshot in the XDMF sidecar (a text file: the
  // run file stays open, so that space freed by replaced checkpoints is reused).
  const int index = static_cast<int>(snapshots_);
  write_together([&](std::int64_t file, std::int64_t transfer) {
    write_snapshot_group(file, transfer, index, snapshot);
  });
  ++snapshots_;
  if (comm_.rank() == 0) {
    const auto held = static_cast<std::int64_t>(snapshot.id.size());
    snapshot_list_.push_back({index, snapshot.time, snapshot.rows.total_or(held)});
    RunFileWriter::write_snapshot_sidecar(path_, snapshot_list_);
  }
}

void RunOutput::finish(const RootWrite& last) {
  if (shared_) open_root();
  if (root_) {
    last(*root_);
    root_->finish();
    root_.reset();
  }
}

void RunOutput::abandon(const RootWrite& last) {
  if (shared_) open_root();
  if (root_) {
    last(*root_);
    root_->flush();
    root_.reset();  // closes without touching `complete`
  }
}

}  // namespace granwave
