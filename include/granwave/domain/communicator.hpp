#pragma once
// What the integrator, neighbour search and probes may ask of the parallel machinery.
// One call per step or per rebuild (never per particle), so a virtual interface costs
// nothing measurable. SerialCommunicator is the one-process implementation; the MPI one
// is granwave/parallel/mpi_communicator.hpp.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/domain/box.hpp"

namespace granwave {

// How the neighbour search must bin particles along z. A rank that holds the whole
// periodic length wraps its cell grid; a slab does not, and places each ghost at the
// periodic image next to the slab (z + ghost_z_shift) for binning only.
// A contiguous range of layers [first, end).
struct LayerRange {
  int first = 0;
  int end = 0;
  int count() const { return end - first; }
};

struct HaloBinning {
  bool wrap_z = true;
  std::vector<double> ghost_z_shift;  // [ghosts]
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

  // Once, after every rank built the same whole packing: keep this rank's slab (and, when
  // given, the contact entries of the particles kept). `halo_width` is the interaction
  // range 2 a_max + skin; layer_z the nominal z of each layer (increasing).
  virtual void distribute(ParticleStore& particles, ContactList* contacts, const Box& box,
                          const std::vector<double>& layer_z, double halo_width) = 0;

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

  // The layers this rank sums (its slab's; all of them on one process). Valid after
  // distribute().
  virtual LayerRange home_layers(int n_layers) const = 0;

  // Per-layer sums of per-particle rows (`width` numbers per owned particle, owned
  // particles ordered by id) of this rank's home layers only, each layer summed in
  // increasing global id whatever the decomposition, so the sums are bitwise the same on
  // any number of ranks: [home_layers().count() * width] into `home_sums` (its capacity is
  // reused, so a caller that keeps it allocates nothing). Rows of particles that left their
  // layer's home slab go home point-to-point to the two z neighbours; only when a row
  // somewhere must go further (agreed in the reduction below) do all ranks exchange.
  // `also_sum` is summed over all ranks in place within that same integer reduction, so a
  // caller's own counters cost no extra collective.
  virtual void home_layer_sums(std::span<const double> rows, int width,
                               std::span<const std::int32_t> layer, std::span<const GlobalId> id,
                               int n_layers, std::span<std::int64_t> also_sum,
                               std::vector<double>& home_sums) = 0;
  // The same sums of every layer, [n_layers * width] on every rank: home_layer_sums and a
  // copy of every home block to every rank. For code that needs all layers everywhere
  // (relaxation checks, layer heights), not for the per-sample path.
  virtual std::vector<double> layer_sums(std::span<const double> rows, int width,
                                         std::span<const std::int32_t> layer,
                                         std::span<const GlobalId> id, int n_layers) = 0;
  // Blocks of home-layer values gathered on rank 0: `block` is [rows * home count] (row r,
  // home layer k at r * count + k) on every rank; rank 0 gets `all` = [rows * n_layers]
  // (row r, layer l at r * n_layers + l); the other ranks get `all` empty. Collective.
  virtual void gather_layers_to_root(std::span<const double> block, int rows, int n_layers,
                                     std::vector<double>& all) = 0;

  // Concatenation over ranks in rank order, on rank 0 (empty elsewhere).
  virtual std::vector<double> gather_to_root(std::span<const double> values) = 0;
  virtual std::vector<std::int64_t> gather_to_root(std::span<const std::int64_t> values) = 0;

  // Collective: the ranks with the same `color` become one new communicator, ranked in
  // this one's order (for ensembles of independent runs). A one-rank group is a
  // SerialCommunicator, as a one-rank job is. This default serves single processes only.
  virtual std::unique_ptr<Communicator> split(int color);
};

// Rank 0's `value` on every rank (collective). For a branch towards collectives decided by
// what a rank sees, e.g. whether a file exists: ranks may see a shared file system
// differently (caches, a file written meanwhile), and must still take the same branch.
bool decided_by_root(Communicator& communicator, bool value);

// Sums rows by layer in the given (id) order: the serial meaning of layer_sums.
std::vector<double> sum_rows_by_layer(std::span<const double> rows, int width,
                                      std::span<const std::int32_t> layer, int n_layers);
// The same into `sums` ([n_layers * width], capacity reused).
void sum_rows_by_layer(std::span<const double> rows, int width, std::span<const std::int32_t> layer,
                       int n_layers, std::vector<double>& sums);

// One process: periodic images are resolved per pair (Box::minimum_image_shift), so
// there are no ghosts and nothing to exchange.
class SerialCommunicator final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void abort(int) override {}
  int count_failed_ranks(bool failed, double) override { return failed ? 1 : 0; }
  void distribute(ParticleStore&, ContactList*, const Box&, const std::vector<double>&,
                  double) override {}
  void migrate_and_rebuild_halo(ParticleStore& particles, ContactList& contacts) override;
  void update_halo(ParticleStore&) override {}
  const HaloBinning& binning() const override { return binning_; }
  double max_all(double value) override { return value; }
  void sum_all(std::span<std::int64_t>) override {}
  LayerRange home_layers(int n_layers) const override { return {0, n_layers}; }
  void home_layer_sums(std::span<const double> rows, int width, std::span<const std::int32_t> layer,
                       std::span<const GlobalId> id, int n_layers, std::span<std::int64_t> also_sum,
                       std::vector<double>& home_sums) override;
  void gather_layers_to_root(std::span<const double> block, int, int,
                             std::vector<double>& all) override {
    all.assign(block.begin(), block.end());
  }
  std::vector<double> layer_sums(std::span<const double> rows, int width,
                                 std::span<const std::int32_t> layer, std::span<const GlobalId>,
                                 int n_layers) override {
    return sum_rows_by_layer(rows, width, layer, n_layers);
  }
  std::vector<double> gather_to_root(std::span<const double> v) override {
    return {v.begin(), v.end()};
  }
  std::vector<std::int64_t> gather_to_root(std::span<const std::int64_t> v) override {
    return {v.begin(), v.end()};
  }

 private:
  HaloBinning binning_;
};

}  // namespace granwave
