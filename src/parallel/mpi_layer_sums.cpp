// MpiCommunicator's per-layer sums: each layer summed on its home rank (the one whose slab
// holds it in the decomposition) in increasing global id, with the rows of particles that
// migrated out of their layer's slab ("strays") sent home. Between neighbour-list rebuilds a
// particle moves less than the skin, so strays belong to a z neighbour; a stray that does
// not is still handled, by an exchange among all ranks that every rank agrees on in the
// caller's integer reduction.
#include <algorithm>
#include <bit>
#include <numeric>

#include "granwave/domain/debug_jitter.hpp"
#include "granwave/parallel/mpi_communicator.hpp"
#include "mpi_exchange.hpp"

namespace granwave {

namespace {
// Messages travelling to the upper (rank + 1) and lower (rank - 1) neighbour; with two
// ranks both neighbours are the same rank, and the tags keep the directions apart.
constexpr int kTagUp = 7301, kTagDown = 7302;

void append_record(std::vector<double>& out, const double* row, int width, GlobalId id, int layer) {
  out.insert(out.end(), row, row + width);
  out.push_back(std::bit_cast<double>(static_cast<std::int64_t>(id)));
  out.push_back(std::bit_cast<double>(static_cast<std::int64_t>(layer)));
}
}  // namespace

LayerRange MpiCommunicator::home_layers(int n_layers) const {
  if (!decomposition_) return {0, n_layers};
  const Slab& slab = decomposition_->slab(rank_);
  return {slab.first_layer, slab.end_layer};
}

void MpiCommunicator::exchange_with_neighbours() {
  LayerSumBuffers& b = sums_;
  const int up = (rank_ + 1) % size_, down = (rank_ + size_ - 1) % size_;
  long long send_up = static_cast<long long>(b.to_up.size()),
            send_down = static_cast<long long>(b.to_down.size()), from_down = 0, from_up = 0;
  MPI_Request requests[4];
  debug_jitter();
  MPI_Irecv(&from_down, 1, MPI_LONG_LONG, down, kTagUp, comm_, &requests[0]);
  MPI_Irecv(&from_up, 1, MPI_LONG_LONG, up, kTagDown, comm_, &requests[1]);
  MPI_Isend(&send_up, 1, MPI_LONG_LONG, up, kTagUp, comm_, &requests[2]);
  MPI_Isend(&send_down, 1, MPI_LONG_LONG, down, kTagDown, comm_, &requests[3]);
  MPI_Waitall(4, requests, MPI_STATUSES_IGNORE);
  b.from_down.resize(static_cast<std::size_t>(from_down));
  b.from_up.resize(static_cast<std::size_t>(from_up));
  int n = 0;
  debug_jitter();
  if (from_down > 0)
    MPI_Irecv(b.from_down.data(), static_cast<int>(from_down), MPI_DOUBLE, down, kTagUp, comm_,
              &requests[n++]);
  if (from_up > 0)
    MPI_Irecv(b.from_up.data(), static_cast<int>(from_up), MPI_DOUBLE, up, kTagDown, comm_,
              &requests[n++]);
  if (send_up > 0)
    MPI_Isend(b.to_up.data(), static_cast<int>(send_up), MPI_DOUBLE, up, kTagUp, comm_,
              &requests[n++]);
  if (send_down > 0)
    MPI_Isend(b.to_down.data(), static_cast<int>(send_down), MPI_DOUBLE, down, kTagDown, comm_,
              &requests[n++]);
  MPI_Waitall(n, requests, MPI_STATUSES_IGNORE);
}

void MpiCommunicator::exchange_with_all(std::span<const double> rows, int width,
                                        std::span<const std::int32_t> layer,
                                        std::span<const GlobalId> id) {
  // Rare (a particle further than a neighbouring slab from its layer's home): every stray
  // goes straight home, the ones for neighbours included.
  LayerSumBuffers& b = sums_;
  std::vector<std::vector<double>> away(size_);
  auto add = [&](std::span<const double> records) {
    const std::size_t record = static_cast<std::size_t>(width) + 2;
    for (std::size_t k = 0; k < records.size(); k += record) {
      const auto l = std::bit_cast<std::int64_t>(records[k + width + 1]);
      auto& out = away[decomposition_->rank_of_layer(static_cast<int>(l))];
      out.insert(out.end(), records.begin() + k, records.begin() + k + record);
    }
  };
  add(b.to_up);
  add(b.to_down);
  for (std::size_t i : b.far_rows)
    append_record(away[decomposition_->rank_of_layer(layer[i])], rows.data() + i * width, width,
                  id[i], layer[i]);
  b.from_down = mpi_detail::all_to_all(comm_, away);
  b.from_up.clear();
}

void MpiCommunicator::home_layer_sums(std::span<const double> rows, int width,
                                      std::span<const std::int32_t> layer,
                                      std::span<const GlobalId> id, int n_layers,
                                      std::span<std::int64_t> also_sum,
                                      std::vector<double>& home_sums) {
  LayerSumBuffers& b = sums_;
  const LayerRange home = home_layers(n_layers);
  const int up = (rank_ + 1) % size_, down = (rank_ + size_ - 1) % size_;
  b.home_rows.clear();
  b.far_rows.clear();
  b.to_up.clear();
  b.to_down.clear();
  for (std::size_t i = 0; i < layer.size(); ++i) {
    const int l = layer[i];
    if (l >= home.first && l < home.end) {
      b.home_rows.push_back(i);
      continue;
    }
    const int owner = decomposition_->rank_of_layer(l);
    if (owner == up)
      append_record(b.to_up, rows.data() + i * width, width, id[i], l);
    else if (owner == down)
      append_record(b.to_down, rows.data() + i * width, width, id[i], l);
    else
      b.far_rows.push_back(i);
  }
  // One reduction: the caller's counters and the number of rows that must travel further
  // than a neighbour, so that every rank takes the same path below.
  b.reduction.assign(also_sum.begin(), also_sum.end());
  b.reduction.push_back(static_cast<std::int64_t>(b.far_rows.size()));
  sum_all(b.reduction);
  std::copy(b.reduction.begin(), b.reduction.end() - 1, also_sum.begin());
  const int record = width + 2;
  if (b.reduction.back() == 0)
    exchange_with_neighbours();
  else
    exchange_with_all(rows, width, layer, id);

  home_sums.assign(static_cast<std::size_t>(home.count()) * width, 0.0);
  auto add = [&](int l, const double* row) {
    double* target = home_sums.data() + static_cast<std::size_t>(l - home.first) * width;
    for (int k = 0; k < width; ++k) target[k] += row[k];
  };
  if (b.from_down.empty() && b.from_up.empty()) {
    // The home rows are in id order already (owned particles are ordered by id).
    for (std::size_t i : b.home_rows) add(layer[i], rows.data() + i * width);
    return;
  }
  b.entries.clear();
  for (std::size_t i : b.home_rows) b.entries.push_back({id[i], layer[i], rows.data() + i * width});
  for (const std::vector<double>* from : {&b.from_down, &b.from_up})
    for (std::size_t k = 0; k < from->size(); k += record) {
      const double* r = from->data() + k;
      b.entries.push_back({static_cast<GlobalId>(std::bit_cast<std::int64_t>(r[width])),
                           static_cast<int>(std::bit_cast<std::int64_t>(r[width + 1])), r});
    }
  std::sort(b.entries.begin(), b.entries.end(),
            [](const StrayEntry& a, const StrayEntry& c) { return a.id < c.id; });
  for (const StrayEntry& e : b.entries) add(e.layer, e.row);
}

std::vector<double> MpiCommunicator::layer_sums(std::span<const double> rows, int width,
                                                std::span<const std::int32_t> layer,
                                                std::span<const GlobalId> id, int n_layers) {
  std::vector<double> own;
  home_layer_sums(rows, width, layer, id, n_layers, {}, own);
  // Copies of the home blocks, never sums, so the bits are those of the home rank.
  std::vector<int>& counts = sums_.counts;
  std::vector<int>& displs = sums_.displs;
  counts.resize(size_);
  displs.resize(size_);
  for (int q = 0; q < size_; ++q) {
    const Slab& s = decomposition_->slab(q);
    counts[q] = (s.end_layer - s.first_layer) * width;
    displs[q] = s.first_layer * width;
  }
  std::vector<double> all(static_cast<std::size_t>(n_layers) * width);
  debug_jitter();
  MPI_Allgatherv(own.data(), static_cast<int>(own.size()), MPI_DOUBLE, all.data(), counts.data(),
                 displs.data(), MPI_DOUBLE, comm_);
  return all;
}

void MpiCommunicator::gather_layers_to_root(std::span<const double> block, int rows, int n_layers,
                                            std::vector<double>& all) {
  // Rank q's block is rows x (its layer count), row-major; rank 0 receives the blocks in
  // rank order and interleaves them into rows x n_layers.
  LayerSumBuffers& b = sums_;
  b.counts.resize(size_);
  b.displs.resize(size_);
  for (int q = 0; q < size_; ++q) {
    const Slab& s = decomposition_->slab(q);
    b.counts[q] = (s.end_layer - s.first_layer) * rows;
  }
  std::exclusive_scan(b.counts.begin(), b.counts.end(), b.displs.begin(), 0);
  if (rank_ == 0) b.gathered.resize(static_cast<std::size_t>(n_layers) * rows);
  debug_jitter();
  MPI_Gatherv(block.data(), static_cast<int>(block.size()), MPI_DOUBLE, b.gathered.data(),
              b.counts.data(), b.displs.data(), MPI_DOUBLE, 0, comm_);
  if (rank_ != 0) {
    all.clear();
    return;
  }
  all.resize(static_cast<std::size_t>(n_layers) * rows);
  for (int q = 0; q < size_; ++q) {
    const Slab& s = decomposition_->slab(q);
    const int count = s.end_layer - s.first_layer;
    const double* from = b.gathered.data() + b.displs[q];
    for (int r = 0; r < rows; ++r)
      std::copy(from + static_cast<std::size_t>(r) * count,
                from + static_cast<std::size_t>(r + 1) * count,
                all.data() + static_cast<std::size_t>(r) * n_layers + s.first_layer);
  }
}

}  // namespace granwave
