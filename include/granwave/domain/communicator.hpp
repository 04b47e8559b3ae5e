#pragma once
// What the integrator, neighbour search and probes may ask of the parallel machinery.
// One call per step or per rebuild (never per particle), so a virtual interface costs
// nothing measurable. SerialCommunicator is the one-process implementation; the MPI one
// lives with the drivers' MPI code.
#include <cstdint>
#include <span>

#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"

namespace granwave {

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;

  // At neighbour-list rebuilds: hand particles that left this rank's slab (with their
  // contact entries) to their new owner and rebuild the set of ghosts.
  virtual void migrate_and_rebuild_halo(ParticleStore& particles, ContactList& contacts) = 0;
  // Every step: refresh ghosts' positions, velocities and spins from their owners.
  virtual void update_halo(ParticleStore& particles) = 0;

  // Reductions. Sums are element-wise over ranks and must combine rank contributions in
  // rank order, so results do not depend on message timing.
  virtual double max_all(double value) = 0;
  virtual void sum_all(std::span<double> values) = 0;
  virtual void sum_all(std::span<std::int64_t> values) = 0;
};

// One process: periodic images are resolved per pair (Box::minimum_image_shift), so
// there are no ghosts and nothing to exchange.
class SerialCommunicator final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void migrate_and_rebuild_halo(ParticleStore&, ContactList&) override {}
  void update_halo(ParticleStore&) override {}
  double max_all(double value) override { return value; }
  void sum_all(std::span<double>) override {}
  void sum_all(std::span<std::int64_t>) override {}
};

}  // namespace granwave
