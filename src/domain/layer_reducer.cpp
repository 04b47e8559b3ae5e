// Each layer is summed on its home rank in increasing global id, with the rows of particles
// that migrated out of their layer's slab ("strays") sent home. Between neighbour-list
// rebuilds a particle moves less than the skin, so strays belong to a z neighbour; a stray
// that does not is still handled, by an exchange among all ranks that every rank agrees on
// in the caller's integer reduction.
#include "granwave/domain/layer_reducer.hpp"

#include <algorithm>
#include <bit>
#include <numeric>

namespace granwave {

namespace {
void append_record(std::vector<double>& out, const double* row, int width, GlobalId id, int layer) {
  out.insert(out.end(), row, row + width);
  out.push_back(std::bit_cast<double>(static_cast<std::int64_t>(id)));
  out.push_back(std::bit_cast<double>(static_cast<std::int64_t>(layer)));
}

LayerRange slab_layers(const SlabDecomposition& slabs, int rank) {
  const Slab& slab = slabs.slab(rank);
  return {slab.first_layer, slab.end_layer};
}
}  // namespace

LayerRange home_layers(const Communicator& communicator, int n_layers) {
  const SlabDecomposition* slabs = communicator.decomposition();
  return slabs ? slab_layers(*slabs, communicator.rank()) : LayerRange{0, n_layers};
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

void LayerReducer::sort_rows(const SlabDecomposition& slabs, int rank, int size,
                             std::span<const double> rows, int width,
                             std::span<const std::int32_t> layer, std::span<const GlobalId> id,
                             LayerRange home) {
  const int up = (rank + 1) % size, down = (rank + size - 1) % size;
  home_rows_.clear();
  far_rows_.clear();
  to_up_.clear();
  to_down_.clear();
  for (std::size_t i = 0; i < layer.size(); ++i) {
    const int l = layer[i];
    if (l >= home.first && l < home.end) {
      home_rows_.push_back(i);
      continue;
    }
    const int owner = slabs.rank_of_layer(l);
    if (owner == up)
      append_record(to_up_, rows.data() + i * width, width, id[i], l);
    else if (owner == down)
      append_record(to_down_, rows.data() + i * width, width, id[i], l);
    else
      far_rows_.push_back(i);
  }
}

void LayerReducer::exchange_with_all(Communicator& communicator, const SlabDecomposition& slabs,
                                     std::span<const double> rows, int width,
                                     std::span<const std::int32_t> layer,
                                     std::span<const GlobalId> id) {
  // Rare (a particle further than a neighbouring slab from its layer's home): every stray
  // goes straight home, the ones for neighbours included.
  std::vector<std::vector<double>> away(communicator.size());
  auto add = [&](std::span<const double> records) {
    const std::size_t record = static_cast<std::size_t>(width) + 2;
    for (std::size_t k = 0; k < records.size(); k += record) {
      const auto l = std::bit_cast<std::int64_t>(records[k + width + 1]);
      auto& out = away[slabs.rank_of_layer(static_cast<int>(l))];
      out.insert(out.end(), records.begin() + k, records.begin() + k + record);
    }
  };
  add(to_up_);
  add(to_down_);
  for (std::size_t i : far_rows_)
    append_record(away[slabs.rank_of_layer(layer[i])], rows.data() + i * width, width, id[i],
                  layer[i]);
  from_down_ = communicator.all_to_all(away);
  from_up_.clear();
}

void LayerReducer::sum_home_rows(std::span<const double> rows, int width,
                                 std::span<const std::int32_t> layer, std::span<const GlobalId> id,
                                 LayerRange home, std::vector<double>& home_sums) {
  home_sums.assign(static_cast<std::size_t>(home.count()) * width, 0.0);
  auto add = [&](int l, const double* row) {
    double* target = home_sums.data() + static_cast<std::size_t>(l - home.first) * width;
    for (int k = 0; k < width; ++k) target[k] += row[k];
  };
  if (from_down_.empty() && from_up_.empty()) {
    // The home rows are in id order already (owned particles are ordered by id).
    for (std::size_t i : home_rows_) add(layer[i], rows.data() + i * width);
    return;
  }
  const int record = width + 2;
  entries_.clear();
  for (std::size_t i : home_rows_) entries_.push_back({id[i], layer[i], rows.data() + i * width});
  for (const std::vector<double>* from : {&from_down_, &from_up_})
    for (std::size_t k = 0; k < from->size(); k += record) {
      const double* r = from->data() + k;
      entries_.push_back({static_cast<GlobalId>(std::bit_cast<std::int64_t>(r[width])),
                          static_cast<int>(std::bit_cast<std::int64_t>(r[width + 1])), r});
    }
  std::sort(entries_.begin(), entries_.end(),
            [](const Entry& a, const Entry& c) { return a.id < c.id; });
  for (const Entry& e : entries_) add(e.layer, e.row);
}

void LayerReducer::home_layer_sums(Communicator& communicator, std::span<const double> rows,
                                   int width, std::span<const std::int32_t> layer,
                                   std::span<const GlobalId> id, int n_layers,
                                   std::span<std::int64_t> also_sum,
                                   std::vector<double>& home_sums) {
  const SlabDecomposition* slabs = communicator.decomposition();
  if (!slabs) {
    communicator.count_layer_reduction(false);
    communicator.sum_all(also_sum);
    sum_rows_by_layer(rows, width, layer, n_layers, home_sums);
    return;
  }
  const LayerRange home = slab_layers(*slabs, communicator.rank());
  sort_rows(*slabs, communicator.rank(), communicator.size(), rows, width, layer, id, home);
  // One reduction: the caller's counters and the number of rows that must travel further
  // than a neighbour, so that every rank takes the same path below.
  reduction_.assign(also_sum.begin(), also_sum.end());
  reduction_.push_back(static_cast<std::int64_t>(far_rows_.size()));
  communicator.sum_all(reduction_);
  std::copy(reduction_.begin(), reduction_.end() - 1, also_sum.begin());
  communicator.count_layer_reduction(reduction_.back() != 0);
  if (reduction_.back() == 0)
    communicator.exchange_with_neighbours(to_up_, to_down_, from_down_, from_up_);
  else
    exchange_with_all(communicator, *slabs, rows, width, layer, id);
  sum_home_rows(rows, width, layer, id, home, home_sums);
}

std::vector<double> LayerReducer::layer_sums(Communicator& communicator,
                                             std::span<const double> rows, int width,
                                             std::span<const std::int32_t> layer,
                                             std::span<const GlobalId> id, int n_layers) {
  const SlabDecomposition* slabs = communicator.decomposition();
  if (!slabs) return sum_rows_by_layer(rows, width, layer, n_layers);
  home_layer_sums(communicator, rows, width, layer, id, n_layers, {}, own_);
  // Copies of the home blocks, never sums, so the bits are those of the home rank. Slabs
  // are contiguous in rank order, so the concatenation is in layer order.
  counts_.resize(communicator.size());
  for (int q = 0; q < communicator.size(); ++q) counts_[q] = slab_layers(*slabs, q).count() * width;
  std::vector<double> all;
  communicator.all_gather(own_, counts_, all);
  return all;
}

void LayerReducer::gather_layers_to_root(Communicator& communicator, std::span<const double> block,
                                         int rows, int n_layers, std::vector<double>& all) {
  const SlabDecomposition* slabs = communicator.decomposition();
  if (!slabs) {
    all.assign(block.begin(), block.end());
    return;
  }
  // Rank q's block is rows x (its layer count), row-major; rank 0 receives the blocks in
  // rank order and interleaves them into rows x n_layers.
  counts_.resize(communicator.size());
  for (int q = 0; q < communicator.size(); ++q) counts_[q] = slab_layers(*slabs, q).count() * rows;
  communicator.gather_to_root(block, counts_, gathered_);
  if (communicator.rank() != 0) {
    all.clear();
    return;
  }
  all.resize(static_cast<std::size_t>(n_layers) * rows);
  std::size_t offset = 0;
  for (int q = 0; q < communicator.size(); ++q) {
    const LayerRange s = slab_layers(*slabs, q);
    const double* from = gathered_.data() + offset;
    for (int r = 0; r < rows; ++r)
      std::copy(from + static_cast<std::size_t>(r) * s.count(),
                from + static_cast<std::size_t>(r + 1) * s.count(),
                all.data() + static_cast<std::size_t>(r) * n_layers + s.first);
    offset += static_cast<std::size_t>(s.count()) * rows;
  }
}

std::vector<double> layer_sums(Communicator& communicator, std::span<const double> rows, int width,
                               std::span<const std::int32_t> layer, std::span<const GlobalId> id,
                               int n_layers) {
  LayerReducer reducer;
  return reducer.layer_sums(communicator, rows, width, layer, id, n_layers);
}

}  // namespace granwave
