#pragma once
// Samples of a run kept in memory between writes: each rank holds its home layers of up to
// `capacity` samples, and flush() moves them into the run file in one go. Every rank must
// call flush() at the same samples (it is collective); Simulation::run decides that from
// values all ranks share (the buffer filling up, checkpoints, and rank 0's clock carried in
// the sample's reduction).
#include <cstdint>
#include <vector>

#include "granwave/domain/communicator.hpp"
#include "granwave/io/run_file.hpp"
#include "granwave/probes/layer_probe.hpp"

namespace granwave {

class SampleBuffer {
 public:
  // Enough samples that a batch of the bar's layers is about a mebibyte on the writer.
  static int default_capacity(int n_layers, int layer_fields);

  SampleBuffer(int capacity, int layer_fields, int global_fields);
  int size() const { return static_cast<int>(time_.size()); }
  bool full() const { return size() >= capacity_; }
  // Keeps the sample's home layers, time and globals.
  void add(double time, const Sample& sample);
  // Writes the buffered samples and empties the buffer. Collective. This gathers the home
  // blocks to rank 0 (MPI_Gatherv), which appends them through `writer` (null elsewhere);
  // stage 2 of the parallel output replaces the gather by collective writes of every rank's
  // own layers.
  void flush(Communicator& communicator, RunFileWriter* writer);

 private:
  int capacity_, layer_fields_, global_fields_;
  int n_layers_ = 0;
  std::vector<double> time_;
  std::vector<double> layers_;   // [samples][fields][home layers]
  std::vector<double> globals_;  // [samples][global fields]
  std::vector<double> gathered_;
};

}  // namespace granwave
