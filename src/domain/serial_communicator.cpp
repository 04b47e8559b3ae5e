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

void SerialCommunicator::migrate_and_rebuild_halo(ParticleStore& particles, ContactList&) {
  // Nothing migrates, but keep the promise that owned particles are ordered by id (the
  // contact list follows by ids at the next build).
  ++exchange_counts_.rebuilds;
  particles.clear_ghosts();
  particles.sort_locals_by_id();
}

}  // namespace granwave
