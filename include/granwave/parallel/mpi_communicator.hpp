#pragma once
// The bar split along z over MPI ranks: contiguous slabs of whole layers (balanced by
// particle count), ghosts for the boundary layers, migration with contact history, and
// the decomposition-independent reductions the Communicator interface promises.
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
                  const std::vector<double>& layer_z, double halo_width) override;
  void migrate_and_rebuild_halo(ParticleStore& particles, ContactList& contacts) override;
  void update_halo(ParticleStore& particles) override;
  const HaloBinning& binning() const override { return binning_; }
  double max_all(double value) override;
  void sum_all(std::span<std::int64_t> values) override;
  LayerRange home_layers(int n_layers) const override;
  void home_layer_sums(std::span<const double> rows, int width, std::span<const std::int32_t> layer,
                       std::span<const GlobalId> id, int n_layers, std::span<std::int64_t> also_sum,
                       std::vector<double>& home_sums) override;
  std::vector<double> layer_sums(std::span<const double> rows, int width,
                                 std::span<const std::int32_t> layer, std::span<const GlobalId> id,
                                 int n_layers) override;
  void gather_layers_to_root(std::span<const double> block, int rows, int n_layers,
                             std::vector<double>& all) override;
  std::vector<double> gather_to_root(std::span<const double> values) override;
  std::vector<std::int64_t> gather_to_root(std::span<const std::int64_t> values) override;
  std::unique_ptr<Communicator> split(int color) override;

  const SlabDecomposition& decomposition() const { return *decomposition_; }
  // For the parallel-I/O layer, which opens files on this communicator's ranks.
  MPI_Comm native() const { return comm_; }

 private:
  int owner_of(double z) const;
  void migrate(ParticleStore& particles, ContactList& contacts);
  void rebuild_halo(ParticleStore& particles);

  MPI_Comm comm_;
  // A duplicate of comm_ for count_failed_ranks only, whose reduction must not meet a
  // collective that other ranks started on comm_.
  MPI_Comm failure_comm_ = MPI_COMM_NULL;
  bool owned_ = false;
  int rank_ = 0, size_ = 1;
  std::optional<SlabDecomposition> decomposition_;
  Box box_;
  double halo_width_ = 0.0;
  HaloBinning binning_{false, {}};
  // Halo plan of the last rebuild: owned particles to send to each rank, ghosts expected
  // from each rank (in that order after the owned particles).
  std::vector<std::vector<std::uint32_t>> halo_send_;
  std::vector<int> halo_receive_;

  // Layer sums (mpi_layer_sums.cpp), with their buffers kept between calls.
  struct StrayEntry {
    GlobalId id;
    int layer;
    const double* row;
  };
  struct LayerSumBuffers {
    std::vector<std::size_t> home_rows;  // indices of rows summed here
    std::vector<std::size_t> far_rows;   // of rows whose home is not a z neighbour
    // Records of rows for the upper and lower neighbour, and received from them: the row,
    // then its id and layer (as doubles holding the integers' bits).
    std::vector<double> to_up, to_down, from_up, from_down;
    std::vector<std::int64_t> reduction;
    std::vector<StrayEntry> entries;
    std::vector<double> gathered;
    std::vector<int> counts, displs;
  };
  void exchange_with_neighbours();
  void exchange_with_all(std::span<const double> rows, int width,
                         std::span<const std::int32_t> layer, std::span<const GlobalId> id);
  LayerSumBuffers sums_;
};

}  // namespace granwave
