#pragma once
// Samples of a run kept in memory between writes: each rank holds its home layers of up to
// `capacity` samples, which go into the run file in one go (RunOutput::write_samples).
// Writing is collective, so every rank must write at the same samples; Simulation::run
// decides that from values all ranks share (the buffer filling up, checkpoints, and rank
// 0's clock carried in the sample's reduction).
#include <cstdint>
#include <span>
#include <vector>

#include "granwave/domain/communicator.hpp"
#include "granwave/domain/layer_reducer.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/probes/layer_probe.hpp"

namespace granwave {

class SampleBuffer {
 public:
  // Samples per batch, the same on every rank (collective: the smallest of the ranks'
  // values). A rank's value is as many samples of its home layers as fit in
  // batch_bytes() (at most 1024); the smallest is that of the rank with the most layers.
  // Every rank must write at the same samples (the writes are collective), so a capacity
  // that followed each rank's own layer count would fill at different samples on ranks
  // holding different numbers of layers, and the job would hang in the first write.
  // Each batch costs a collective set_extent and H5Dwrite per dataset, with a large fixed
  // part (measured about 0.7 ms per dataset on 2 ranks of a loaded 2-core machine), so
  // batches are made large; rank 0's once-a-second write still bounds what a crash loses.
  static int shared_capacity(Communicator& communicator, int n_layers, int layer_fields);
  // 4 MiB, or GRANWAVE_SAMPLE_BATCH_BYTES (bytes, >= 1) when set: tests shrink batches
  // with it so that short runs fill and write many of them.
  static long batch_bytes();

  SampleBuffer(int capacity, int layer_fields, int global_fields);
  int size() const { return static_cast<int>(time_.size()); }
  bool full() const { return size() >= capacity_; }
  // Keeps the sample's home layers, time and globals.
  void add(double time, const Sample& sample);
  // The buffered samples: times [size], home layers [size][layer fields][home layers],
  // globals [size][global fields].
  std::span<const double> times() const { return time_; }
  std::span<const double> layers() const { return layers_; }
  std::span<const double> globals() const { return globals_; }
  void clear();
  // Gathers the buffered home blocks to rank 0 (MPI_Gatherv), which appends them through
  // `writer` (null elsewhere), and empties the buffer. Collective. Runs on several ranks
  // write their own layers instead (RunOutput, parallel HDF5); this is the one-process
  // path, where the gather is a copy, and a benchmark of what a gather would cost.
  void flush(Communicator& communicator, RunFileWriter* writer);

 private:
  int capacity_, layer_fields_, global_fields_;
  int n_layers_ = 0;
  std::vector<double> time_;
  std::vector<double> layers_;   // [samples][fields][home layers]
  std::vector<double> globals_;  // [samples][global fields]
  std::vector<double> gathered_;
  LayerReducer reducer_;
};

}  // namespace granwave
