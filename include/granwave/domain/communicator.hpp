#pragma once
// What the integrator, neighbour search and probes may ask of the parallel machinery:
// moving particles and plain numbers between ranks, nothing that knows what the numbers
// mean (the per-layer sums built on it are granwave/domain/layer_reducer.hpp). One call
// per step or per rebuild (never per particle), so a virtual interface costs nothing
// measurable. SerialCommunicator is the one-process implementation; the MPI one is
// granwave/parallel/mpi_communicator.hpp.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/domain/box.hpp"
#include "granwave/domain/slab_decomposition.hpp"

namespace granwave {

// How the neighbour search must bin particles along z. A rank that holds the whole
// periodic length wraps its cell grid; a slab does not, and places each ghost at the
// periodic image next to the slab (z + ghost_z_shift) for binning only.
struct HaloBinning {
  bool wrap_z = true;
  std::vector<double> ghost_z_shift;  // [ghosts]
};

// What one rank's communicator did since it was made, for /perf (callers take differences
// over their loop). The counts of rebuilds, reductions and general exchanges follow from
// values all ranks agree on, so they are the same on every rank; the traffic is what this
// rank sent (messages and payload bytes; an all-to-all's non-empty blocks to other ranks
// count as its messages).
struct ExchangeCounts {
  struct Traffic {
    std::int64_t messages = 0;
    std::int64_t bytes = 0;
  };
  std::int64_t rebuilds = 0;                  // migrate_and_rebuild_halo calls
  std::int64_t general_migrations = 0;        // of them, a particle beyond a ring neighbour
  std::int64_t general_halos = 0;             // of them, a halo beyond the ring neighbours
  std::int64_t layer_reductions = 0;          // LayerReducer::home_layer_sums calls
  std::int64_t general_layer_reductions = 0;  // of them, a row beyond a ring neighbour
  Traffic rebuild;             // migration and halo rebuild with the two ring neighbours
  Traffic halo_update;         // every step's ghost refresh
  Traffic neighbour_exchange;  // exchange_with_neighbours (the layer sums' strays)
  Traffic general;             // all-to-all exchanges, to every other rank
};

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Ends every rank after a failure on one of them (the others may be waiting in a
  // collective); returns only on a single process.
  virtual void abort(int exit_status) = 0;
  // Collective, once at the end of a job (the driver's), on a channel of its own so that
  // it cannot meet a collective that other ranks are in: how many ranks came with
  // `failed` (bad input or usage, which every rank normally meets alike). Returns -1 when
  // some rank did not come within `wait_seconds` (it may wait in a collective for this
  // one: the caller must abort); a negative wait_seconds waits for as long as it takes.
  virtual int count_failed_ranks(bool failed, double wait_seconds) = 0;

  // Once, after each rank built its share of the packing (its own slab, or the same whole
  // packing everywhere): keep this rank's slab (and, when given, the contact entries of the
  // particles kept). The slabs follow particles_per_layer, the counts of the whole bar
  // (the same on every rank); layer_z is the nominal z of each layer (increasing) and
  // `halo_width` the interaction range 2 a_max + skin.
  virtual void distribute(ParticleStore& particles, ContactList* contacts, const Box& box,
                          const std::vector<double>& layer_z,
                          const std::vector<std::int64_t>& particles_per_layer,
                          double halo_width) = 0;
  // The slabs of distribute(), one per rank in rank order; null while this process holds
  // the whole bar (one process, or before distribute()).
  virtual const SlabDecomposition* decomposition() const = 0;

  // At neighbour-list rebuilds: hand particles that left this rank's slab (with their
  // contact entries) to their new owner, order the owned particles by id, and rebuild
  // the set of ghosts. `contacts` keeps the history of every owned particle's pairs
  // (owner order is free: it is matched by ids afterwards).
  virtual void migrate_and_rebuild_halo(ParticleStore& particles, ContactList& contacts) = 0;
  // Every step: refresh ghosts' positions, velocities and spins from their owners.
  virtual void update_halo(ParticleStore& particles) = 0;
  virtual const HaloBinning& binning() const = 0;

  // Reductions. Integer sums are exact; max is exact.
  virtual double max_all(double value) = 0;
  virtual void sum_all(std::span<std::int64_t> values) = 0;

  // Concatenation over ranks in rank order, on rank 0 (empty elsewhere).
  virtual std::vector<double> gather_to_root(std::span<const double> values) = 0;
  virtual std::vector<std::int64_t> gather_to_root(std::span<const std::int64_t> values) = 0;
  // The same when every rank knows what each sends (counts[q] from rank q), into `all`
  // (its capacity reused) without a collective for the counts.
  virtual void gather_to_root(std::span<const double> values, std::span<const int> counts,
                              std::vector<double>& all) = 0;
  // The concatenation on every rank, counts known as above.
  virtual void all_gather(std::span<const double> values, std::span<const int> counts,
                          std::vector<double>& all) = 0;
  // blocks[q] to rank q (blocks.size() == size()); returns what every rank sent here,
  // concatenated in rank order. Collective.
  virtual std::vector<double> all_to_all(const std::vector<std::vector<double>>& blocks) = 0;
  // Point to point with the ring neighbours: `to_up` to rank + 1, `to_down` to rank - 1
  // (modulo size()); `from_down` and `from_up` get what those two sent here (resized).
  // Every rank must call it; a rank that sends nothing costs its neighbours one count.
  virtual void exchange_with_neighbours(std::span<const double> to_up,
                                        std::span<const double> to_down,
                                        std::vector<double>& from_down,
                                        std::vector<double>& from_up) = 0;

  // Collective: the ranks with the same `color` become one new communicator, ranked in
  // this one's order (for ensembles of independent runs). A one-rank group is a
  // SerialCommunicator, as a one-rank job is. This default serves single processes only.
  virtual std::unique_ptr<Communicator> split(int color);

  virtual const ExchangeCounts& exchange_counts() const { return exchange_counts_; }
  // For LayerReducer, whose rare path (`general`: rows sent through all_to_all) is its own.
  virtual void count_layer_reduction(bool general) {
    ++exchange_counts_.layer_reductions;
    if (general) ++exchange_counts_.general_layer_reductions;
  }

 protected:
  ExchangeCounts exchange_counts_;
};

// Rank 0's `value` on every rank (collective). For a branch towards collectives decided by
// what a rank sees, e.g. whether a file exists: ranks may see a shared file system
// differently (caches, a file written meanwhile), and must still take the same branch.
bool decided_by_root(Communicator& communicator, bool value);

// One process: periodic images are resolved per pair (Box::minimum_image_shift), so
// there are no ghosts and nothing to exchange; the one rank is its own neighbour.
class SerialCommunicator final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void abort(int) override {}
  int count_failed_ranks(bool failed, double) override { return failed ? 1 : 0; }
  void distribute(ParticleStore&, ContactList*, const Box&, const std::vector<double>&,
                  const std::vector<std::int64_t>&, double) override {}
  const SlabDecomposition* decomposition() const override { return nullptr; }
  void migrate_and_rebuild_halo(ParticleStore& particles, ContactList& contacts) override;
  void update_halo(ParticleStore&) override {}
  const HaloBinning& binning() const override { return binning_; }
  double max_all(double value) override { return value; }
  void sum_all(std::span<std::int64_t>) override {}
  std::vector<double> gather_to_root(std::span<const double> v) override {
    return {v.begin(), v.end()};
  }
  std::vector<std::int64_t> gather_to_root(std::span<const std::int64_t> v) override {
    return {v.begin(), v.end()};
  }
  void gather_to_root(std::span<const double> v, std::span<const int>,
                      std::vector<double>& all) override {
    all.assign(v.begin(), v.end());
  }
  void all_gather(std::span<const double> v, std::span<const int>,
                  std::vector<double>& all) override {
    all.assign(v.begin(), v.end());
  }
  std::vector<double> all_to_all(const std::vector<std::vector<double>>& blocks) override {
    return blocks.at(0);
  }
  void exchange_with_neighbours(std::span<const double> to_up, std::span<const double> to_down,
                                std::vector<double>& from_down,
                                std::vector<double>& from_up) override {
    from_down.assign(to_up.begin(), to_up.end());
    from_up.assign(to_down.begin(), to_down.end());
  }

 private:
  HaloBinning binning_;
};

}  // namespace granwave
