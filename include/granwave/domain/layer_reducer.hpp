#pragma once
// Per-layer sums of per-particle rows that are bitwise the same on any number of ranks,
// built on the Communicator's plain exchanges. Each layer has a home rank (the one whose
// slab holds it) which sums the layer's rows in increasing global id, whatever rank the
// particles are on now.
#include <cstdint>
#include <span>
#include <vector>

#include "granwave/core/particles.hpp"
#include "granwave/domain/communicator.hpp"

namespace granwave {

// A contiguous range of layers [first, end).
struct LayerRange {
  int first = 0;
  int end = 0;
  int count() const { return end - first; }
};

// The layers this rank sums: its slab's, or all of them while one process holds the bar.
LayerRange home_layers(const Communicator& communicator, int n_layers);

// Sums rows by layer in the given (id) order: the one-process meaning of the sums below.
std::vector<double> sum_rows_by_layer(std::span<const double> rows, int width,
                                      std::span<const std::int32_t> layer, int n_layers);
// The same into `sums` ([n_layers * width], capacity reused).
void sum_rows_by_layer(std::span<const double> rows, int width, std::span<const std::int32_t> layer,
                       int n_layers, std::vector<double>& sums);

// Keeps its buffers between calls, so a caller that keeps one allocates nothing per call.
// Every call is collective over `communicator`.
class LayerReducer {
 public:
  // Per-layer sums of `rows` (`width` numbers per owned particle, owned particles ordered
  // by id) of this rank's home layers only: [home_layers().count() * width] into
  // `home_sums` (capacity reused). Rows of particles that left their layer's home slab go
  // home point-to-point to the two z neighbours; only when a row somewhere must go further
  // (agreed in the reduction below) do all ranks exchange. `also_sum` is summed over all
  // ranks in place within that same integer reduction, so a caller's own counters cost no
  // extra collective.
  void home_layer_sums(Communicator& communicator, std::span<const double> rows, int width,
                       std::span<const std::int32_t> layer, std::span<const GlobalId> id,
                       int n_layers, std::span<std::int64_t> also_sum,
                       std::vector<double>& home_sums);
  // The same sums of every layer, [n_layers * width] on every rank: home_layer_sums and a
  // copy of every home block to every rank. For code that needs all layers everywhere
  // (relaxation checks, layer heights), not for the per-sample path.
  std::vector<double> layer_sums(Communicator& communicator, std::span<const double> rows,
                                 int width, std::span<const std::int32_t> layer,
                                 std::span<const GlobalId> id, int n_layers);
  // Blocks of home-layer values gathered on rank 0: `block` is [rows * home count] (row r,
  // home layer k at r * count + k) on every rank; rank 0 gets `all` = [rows * n_layers]
  // (row r, layer l at r * n_layers + l); the other ranks get `all` empty.
  void gather_layers_to_root(Communicator& communicator, std::span<const double> block, int rows,
                             int n_layers, std::vector<double>& all);

 private:
  struct Entry {
    GlobalId id;
    int layer;
    const double* row;
  };
  void sort_rows(const SlabDecomposition& slabs, int rank, int size, std::span<const double> rows,
                 int width, std::span<const std::int32_t> layer, std::span<const GlobalId> id,
                 LayerRange home);
  void exchange_with_all(Communicator& communicator, const SlabDecomposition& slabs,
                         std::span<const double> rows, int width,
                         std::span<const std::int32_t> layer, std::span<const GlobalId> id);
  void sum_home_rows(std::span<const double> rows, int width, std::span<const std::int32_t> layer,
                     std::span<const GlobalId> id, LayerRange home, std::vector<double>& home_sums);

  std::vector<std::size_t> home_rows_;  // indices of rows summed here
  std::vector<std::size_t> far_rows_;   // of rows whose home is not a z neighbour
  // Records of rows for the upper and lower neighbour, and received from them: the row,
  // then its id and layer (as doubles holding the integers' bits).
  std::vector<double> to_up_, to_down_, from_up_, from_down_;
  std::vector<std::int64_t> reduction_;
  std::vector<Entry> entries_;
  std::vector<double> own_, gathered_;
  std::vector<int> counts_;
};

// One call of LayerReducer::layer_sums with buffers of its own.
std::vector<double> layer_sums(Communicator& communicator, std::span<const double> rows, int width,
                               std::span<const std::int32_t> layer, std::span<const GlobalId> id,
                               int n_layers);

}  // namespace granwave
