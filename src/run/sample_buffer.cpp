#include "granwave/run/sample_buffer.hpp"

#include <algorithm>
#include <span>
#include <stdexcept>

namespace granwave {

int SampleBuffer::default_capacity(int home_layers, int layer_fields) {
  const long per_sample =
      static_cast<long>(std::max(home_layers, 1)) * std::max(layer_fields, 1) * 8;
  return static_cast<int>(std::clamp<long>((4L << 20) / per_sample, 1, 1024));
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
  comm.gather_layers_to_root(layers_, samples * layer_fields_, n_layers_, gathered_);
  if (writer) writer->append_samples(time_, gathered_, globals_);
  clear();
}

void SampleBuffer::clear() {
  time_.clear();
  layers_.clear();
  globals_.clear();
}

}  // namespace granwave
