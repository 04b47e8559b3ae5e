#pragma once
// The bar split along z over MPI ranks: contiguous slabs of whole layers (balanced by
// particle count), ghosts for the boundary layers, migration with contact history, and
// the plain exchanges the Communicator interface promises.
#include <mpi.h>

#include <memory>
#include <optional>
#include <vector>

#include "granwave/domain/box.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/domain/slab_decomposition.hpp"

namespace granwave {

class MpiCommunicator final : public Communicator {
 public:
  // Uses `comm` (which must outlive this) unless `owned`, in which case it is freed here.
  explicit MpiCommunicator(MPI_Comm comm, bool owned = false);
  ~MpiCommunicator() override;
  MpiCommunicator(const MpiCommunicator&) = delete;
  MpiCommunicator& operator=(const MpiCommunicator&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void abort(int exit_status) override { MPI_Abort(comm_, exit_status); }
  int count_failed_ranks(bool failed, double wait_seconds) override;
  void distribute(ParticleStore& particles, ContactList* contacts, const Box& box,
                  const std::vector<double>& layer_z,
                  const std::vector<std::int64_t>& particles_per_layer, double halo_width) override;
  void migrate_and_rebuild_halo(ParticleStore& particles, ContactList& contacts) override;
  void update_halo(ParticleStore& particles) override;
  const HaloBinning& binning() const override { return binning_; }
  double max_all(double value) override;
  void sum_all(std::span<std::int64_t> values) override;
  std::vector<double> gather_to_root(std::span<const double> values) override;
  std::vector<std::int64_t> gather_to_root(std::span<const std::int64_t> values) override;
  void gather_to_root(std::span<const double> values, std::span<const int> counts,
                      std::vector<double>& all) override;
  void all_gather(std::span<const double> values, std::span<const int> counts,
                  std::vector<double>& all) override;
  std::vector<double> all_to_all(const std::vector<std::vector<double>>& blocks) override;
  void exchange_with_neighbours(std::span<const double> to_up, std::span<const double> to_down,
                                std::vector<double>& from_down,
                                std::vector<double>& from_up) override;
  std::unique_ptr<Communicator> split(int color) override;

  const SlabDecomposition* decomposition() const override {
    return decomposition_ ? &*decomposition_ : nullptr;
  }
  // For the parallel-I/O layer, which opens files on this communicator's ranks.
  MPI_Comm native() const { return comm_; }

 private:
  int owner_of(double z) const;
  void migrate(ParticleStore& particles, ContactList& contacts);
  void rebuild_halo(ParticleStore& particles);
  // The rebuild's records: with `general`, blocks[q] to rank q (an all-to-all); otherwise
  // blocks[0] to the upper and blocks[1] to the lower ring neighbour. Returns what came,
  // in the senders' rank order, and how many doubles came from each rank (`received`).
  std::vector<double> exchange_blocks(const std::vector<std::vector<double>>& blocks, bool general,
                                      std::vector<std::size_t>& received);

  MPI_Comm comm_;
  // A duplicate of comm_ for count_failed_ranks only, whose reduction must not meet a
  // collective that other ranks started on comm_.
  MPI_Comm failure_comm_ = MPI_COMM_NULL;
  bool owned_ = false;
  int rank_ = 0, size_ = 1;
  std::optional<SlabDecomposition> decomposition_;
  Box box_;
  double halo_width_ = 0.0;
  // Whether some rank's halo reaches beyond its ring neighbours' slabs (slabs thinner than
  // the halo): then every halo rebuild is an all-to-all. Fixed by distribute().
  bool halo_beyond_ring_ = false;
  HaloBinning binning_{false, {}};
  // Halo plan of the last rebuild: owned particles to send to each rank, ghosts expected
  // from each rank (in that order after the owned particles).
  std::vector<std::vector<std::uint32_t>> halo_send_;
  std::vector<int> halo_receive_;
  // update_halo()'s buffers, kept between steps so that a step allocates nothing.
  std::vector<MPI_Request> halo_update_requests_;
  std::vector<std::vector<double>> halo_update_out_;
  std::vector<double> halo_update_in_;

  std::vector<int> displs_;  // of the gathers with known counts
};

}  // namespace granwave
