#include <stdexcept>

#include "granwave/domain/communicator.hpp"

namespace granwave {

std::unique_ptr<Communicator> Communicator::split(int) {
  if (size() != 1) throw std::logic_error("this communicator cannot be split");
  return std::make_unique<SerialCommunicator>();
}

bool decided_by_root(Communicator& communicator, bool value) {
  std::int64_t root_value = communicator.rank() == 0 && value ? 1 : 0;
  communicator.sum_all(std::span<std::int64_t>(&root_value, 1));
  return root_value != 0;
}

void sum_rows_by_layer(std::span<const double> rows, int width, std::span<const std::int32_t> layer,
                       int n_layers, std::vector<double>& sums) {
  sums.assign(static_cast<std::size_t>(n_layers) * width, 0.0);
  for (std::size_t i = 0; i < layer.size(); ++i) {
    double* target = sums.data() + static_cast<std::size_t>(layer[i]) * width;
    const double* row = rows.data() + i * width;
    for (int k = 0; k < width; ++k) target[k] += row[k];
  }
}

std::vector<double> sum_rows_by_layer(std::span<const double> rows, int width,
                                      std::span<const std::int32_t> layer, int n_layers) {
  std::vector<double> sums;
  sum_rows_by_layer(rows, width, layer, n_layers, sums);
  return sums;
}

void SerialCommunicator::home_layer_sums(std::span<const double> rows, int width,
                                         std::span<const std::int32_t> layer,
                                         std::span<const GlobalId>, int n_layers,
                                         std::span<std::int64_t>, std::vector<double>& home_sums) {
  sum_rows_by_layer(rows, width, layer, n_layers, home_sums);
}

void SerialCommunicator::migrate_and_rebuild_halo(ParticleStore& particles, ContactList&) {
  // Nothing migrates, but keep the promise that owned particles are ordered by id (the
  // contact list follows by ids at the next build).
  particles.clear_ghosts();
  particles.sort_locals_by_id();
}

}  // namespace granwave
