#include "granwave/simulation/sample_buffer.hpp"

#include <algorithm>
#include <span>
#include <stdexcept>

#include "granwave/simulation/environment_setting.hpp"

namespace granwave {

long SampleBuffer::batch_bytes() {
  return positive_environment_setting("GRANWAVE_SAMPLE_BATCH_BYTES", 4L << 20);
}

int SampleBuffer::shared_capacity(Communicator& communicator, int n_layers, int layer_fields) {
  const int held = home_layers(communicator, n_layers).count();
  const long per_sample = static_cast<long>(std::max(held, 1)) * std::max(layer_fields, 1) * 8;
  const int own = static_cast<int>(std::clamp<long>(batch_bytes() / per_sample, 1, 1024));
  // The smallest over ranks, so that the environment too may differ between ranks.
  return static_cast<int>(-communicator.max_all(-static_cast<double>(own)));
}

SampleBuffer::SampleBuffer(int capacity, int layer_fields, int global_fields)
    : capacity_(std::max(capacity, 1)), layer_fields_(layer_fields), global_fields_(global_fields) {
  time_.reserve(capacity_);
  globals_.reserve(static_cast<std::size_t>(capacity_) * global_fields_);
}

void SampleBuffer::add(double time, const Sample& sample) {
  if (static_cast<int>(sample.globals.size()) != global_fields_ ||
      sample.layers.size() != static_cast<std::size_t>(layer_fields_) * sample.held.count())
    throw std::invalid_argument("SampleBuffer: a sample of another layout");
  if (time_.empty()) layers_.reserve(static_cast<std::size_t>(capacity_) * sample.layers.size());
  n_layers_ = sample.n_layers;
  time_.push_back(time);
  layers_.insert(layers_.end(), sample.layers.begin(), sample.layers.end());
  globals_.insert(globals_.end(), sample.globals.begin(), sample.globals.end());
}

void SampleBuffer::flush(Communicator& comm, RunFileWriter* writer) {
  const int samples = size();
  if (samples == 0) return;
  // Rows of the gather are (sample, field) pairs, so rank 0 receives each sample's fields
  // over all layers, field-major, as append_sample takes them.
  reducer_.gather_layers_to_root(comm, layers_, samples * layer_fields_, n_layers_, gathered_);
  if (writer) writer->append_samples(time_, gathered_, globals_);
  clear();
}

void SampleBuffer::clear() {
  time_.clear();
  layers_.clear();
  globals_.clear();
}

}  // namespace granwave
