// Home-rank layer sums and gathers of the LayerReducer on an MpiCommunicator against the serial
// sums, bit for bit, with rows that travel to a neighbouring slab and rows that must travel further
// (the exchange among all ranks). Run by ctest at 1, 2, 3 and 4 ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "granwave/domain/layer_reducer.hpp"
#include "granwave/packing/fcc_bar.hpp"
#include "granwave/parallel/mpi_communicator.hpp"

namespace granwave {
namespace {

constexpr int kWidth = 3;
constexpr int kLayers = 24;

// Values of many magnitudes, so that a sum in another order would give other bits.
double value(GlobalId id, int k) {
  const double x = std::sin(1.7 * static_cast<double>(id) + 0.3 * k);
  return std::ldexp(x, static_cast<int>((id * 7 + k * 3) % 40) - 20);
}

struct Slab {
  Packing packing;
  MpiCommunicator comm{MPI_COMM_WORLD};
  LayerReducer reducer;
  Slab() {
    FccBarSpec spec;
    spec.nx = spec.ny = 2;
    spec.layers = kLayers;
    packing = build_fcc_bar(spec);
    comm.distribute(packing.particles, nullptr, packing.box, packing.layer_z,
                    count_per_layer(packing.particles.layer, packing.n_layers),
                    2.2 * packing.particles.radius[0]);
  }
};

// Sums rows of the given layer assignment on this rank's home layers and compares them with
// the serial sums over all particles in id order.
void check_home_sums(const std::function<int(GlobalId, int)>& layer_of) {
  Slab slab;
  const ParticleStore& p = slab.packing.particles;
  const std::size_t n = p.n_local();
  std::vector<double> rows(n * kWidth);
  std::vector<std::int32_t> layer(n);
  for (std::size_t i = 0; i < n; ++i) {
    layer[i] = layer_of(p.id[i], p.layer[i]);
    for (int k = 0; k < kWidth; ++k) rows[i * kWidth + k] = value(p.id[i], k);
  }
  std::int64_t counters[2] = {static_cast<std::int64_t>(n), 1};
  std::vector<double> home;
  slab.reducer.home_layer_sums(slab.comm, rows, kWidth, layer, std::span(p.id.data(), n), kLayers,
                               counters, home);
  const std::int64_t total = counters[0];
  EXPECT_EQ(counters[1], slab.comm.size());

  // The serial meaning: every particle (ids 0..total-1) in id order.
  std::vector<double> all_rows(total * kWidth);
  std::vector<std::int32_t> all_layers(total);
  for (GlobalId id = 0; id < total; ++id) {
    const int true_layer = static_cast<int>(id / 4);  // 2 x 2 particles per layer
    all_layers[id] = layer_of(id, true_layer);
    for (int k = 0; k < kWidth; ++k) all_rows[id * kWidth + k] = value(id, k);
  }
  const std::vector<double> serial = sum_rows_by_layer(all_rows, kWidth, all_layers, kLayers);
  const LayerRange range = home_layers(slab.comm, kLayers);
  // Counted rather than asserted, so that a rank that fails still takes part in the
  // collective below.
  int differing = home.size() == static_cast<std::size_t>(range.count()) * kWidth ? 0 : -1;
  for (int l = range.first; l < range.end && differing >= 0; ++l)
    for (int k = 0; k < kWidth; ++k)
      differing += home[(l - range.first) * kWidth + k] != serial[l * kWidth + k];
  EXPECT_EQ(differing, 0) << "home sums on rank " << slab.comm.rank();
  // And the all-layer sums every rank gets are the same bits.
  EXPECT_EQ(
      slab.reducer.layer_sums(slab.comm, rows, kWidth, layer, std::span(p.id.data(), n), kLayers),
      serial);
}

TEST(LayerSums, HomeRanksSumTheirLayersAsSerially) {
  check_home_sums([](GlobalId, int l) { return l; });
}

TEST(LayerSums, RowsOfNeighbouringSlabs) {
  // Every third particle counted in the layer above or below its own (periodically), as
  // when particles have crossed a slab boundary: those at slab edges go to a neighbour.
  check_home_sums([](GlobalId id, int l) {
    const int shift = id % 3 == 0 ? 1 : (id % 3 == 1 ? -1 : 0);
    return (l + shift + kLayers) % kLayers;
  });
}

TEST(LayerSums, RowsFarFromTheirHome) {
  // Layers scattered over the whole bar: on 4 ranks rows must go two slabs away, and every
  // rank has to agree to take the exchange among all ranks.
  check_home_sums([](GlobalId id, int) { return static_cast<int>((id * 7 + 3) % kLayers); });
}

TEST(LayerSums, OnlyOneRowFarAway) {
  // A single row anywhere that is far from home switches every rank to the general path.
  check_home_sums([](GlobalId id, int l) { return id == 5 ? kLayers - 1 - l : l; });
}

TEST(LayerSums, GatherToRootInterleavesTheHomeBlocks) {
  Slab slab;
  const LayerRange range = home_layers(slab.comm, kLayers);
  constexpr int kRows = 3;
  std::vector<double> block(kRows * range.count());
  for (int r = 0; r < kRows; ++r)
    for (int l = range.first; l < range.end; ++l)
      block[r * range.count() + (l - range.first)] = 1000.0 * r + l;
  std::vector<double> all{1.0};
  slab.reducer.gather_layers_to_root(slab.comm, block, kRows, kLayers, all);
  if (slab.comm.rank() != 0) {
    EXPECT_TRUE(all.empty());
    return;
  }
  ASSERT_EQ(all.size(), static_cast<std::size_t>(kRows * kLayers));
  for (int r = 0; r < kRows; ++r)
    for (int l = 0; l < kLayers; ++l) EXPECT_EQ(all[r * kLayers + l], 1000.0 * r + l);
}

}  // namespace
}  // namespace granwave
