// Box images, slab decomposition and halo plan arithmetic.
#include <gtest/gtest.h>

#include "granwave/domain/box.hpp"
#include "granwave/domain/communicator.hpp"
#include "granwave/domain/slab_decomposition.hpp"

namespace granwave {
namespace {

TEST(Box, MinimumImageShiftIsExactMultipleAndAntisymmetric) {
  Box box{{0, 0, 0}, {8e-3, 8e-3, 0.28}, {true, true, false}};
  const Vec3 d{7.5e-3, -7.9e-3, 0.2};
  const Vec3 s = box.minimum_image_shift(d);
  EXPECT_EQ(s.x, -8e-3);
  EXPECT_EQ(s.y, 8e-3);
  EXPECT_EQ(s.z, 0.0);  // not periodic
  const Vec3 back = box.minimum_image_shift(-d);
  EXPECT_EQ(back.x, -s.x);
  EXPECT_EQ(back.y, -s.y);
}

TEST(Box, WrapFoldsIntoTheBox) {
  Box box{{-1.0, 0, 0}, {1.0, 1, 1}, {true, false, false}};
  EXPECT_DOUBLE_EQ(box.wrap(0, 1.5), -0.5);
  EXPECT_DOUBLE_EQ(box.wrap(0, -3.25), 0.75);
  EXPECT_GE(box.wrap(0, 1.0), -1.0);
  EXPECT_LT(box.wrap(0, 1.0), 1.0);
  EXPECT_EQ(box.wrap(1, 7.0), 7.0);
}

std::vector<double> layer_z(int layers) {
  std::vector<double> z;
  for (int l = 0; l < layers; ++l) z.push_back(l + 0.5);
  return z;
}

TEST(SlabDecomposition, BalancesEqualLayersAndCoversAll) {
  const std::vector<std::int64_t> counts(200, 16);
  for (int ranks : {1, 2, 3, 4, 7}) {
    SlabDecomposition dec(counts, layer_z(200), 0.0, 200.0, ranks);
    int next = 0;
    for (int r = 0; r < ranks; ++r) {
      const Slab& s = dec.slab(r);
      EXPECT_EQ(s.first_layer, next);
      EXPECT_GT(s.end_layer, s.first_layer);
      const int size = s.end_layer - s.first_layer;
      EXPECT_NEAR(size, 200.0 / ranks, 1.0);
      next = s.end_layer;
      EXPECT_EQ(dec.rank_of_layer(s.first_layer), r);
      EXPECT_EQ(dec.rank_of_z(s.first_layer + 0.5), r);
    }
    EXPECT_EQ(next, 200);
    EXPECT_EQ(dec.slab(0).z_lo, 0.0);
    EXPECT_EQ(dec.slab(ranks - 1).z_hi, 200.0);
  }
}

TEST(SlabDecomposition, BalancesByParticleCount) {
  // The first half of the layers is four times as dense.
  std::vector<std::int64_t> counts(100, 4);
  for (int l = 0; l < 50; ++l) counts[l] = 16;
  SlabDecomposition dec(counts, layer_z(100), 0.0, 100.0, 2);
  EXPECT_EQ(dec.slab(0).end_layer, 32);  // 32*16 = 512 of 1000
}

TEST(SlabDecomposition, EveryRankGetsALayer) {
  std::vector<std::int64_t> counts{1000, 1, 1, 1};
  SlabDecomposition dec(counts, layer_z(4), 0.0, 4.0, 4);
  for (int r = 0; r < 4; ++r) EXPECT_EQ(dec.slab(r).end_layer - dec.slab(r).first_layer, 1);
  EXPECT_THROW(SlabDecomposition(counts, layer_z(4), 0.0, 4.0, 5), std::invalid_argument);
}

TEST(HaloPlan, NeighboursAndPeriodicWrap) {
  const std::vector<std::int64_t> counts(12, 1);
  SlabDecomposition dec(counts, layer_z(12), 0.0, 12.0, 3);  // slabs [0,4) [4,8) [8,12)
  const auto open = halo_ranges(dec, 0, 1.5, false, 0.0, 12.0);
  ASSERT_EQ(open.size(), 1u);
  EXPECT_EQ(open[0].from_rank, 1);
  EXPECT_DOUBLE_EQ(open[0].z_lo, 4.0);
  EXPECT_DOUBLE_EQ(open[0].z_hi, 5.5);

  const auto wrapped = halo_ranges(dec, 0, 1.5, true, 0.0, 12.0);
  ASSERT_EQ(wrapped.size(), 2u);
  bool from_last = false;
  for (const HaloRange& h : wrapped)
    if (h.from_rank == 2) {
      from_last = true;
      EXPECT_DOUBLE_EQ(h.z_lo, 10.5);
      EXPECT_DOUBLE_EQ(h.z_hi, 12.0);
      EXPECT_DOUBLE_EQ(h.image_shift, -12.0);
    }
  EXPECT_TRUE(from_last);

  // A halo wider than a slab reaches two ranks.
  const auto wide = halo_ranges(dec, 1, 5.0, false, 0.0, 12.0);
  EXPECT_EQ(wide.size(), 2u);
}

TEST(SerialCommunicator, IsTheIdentity) {
  SerialCommunicator comm;
  EXPECT_EQ(comm.rank(), 0);
  EXPECT_EQ(comm.size(), 1);
  EXPECT_EQ(comm.max_all(3.5), 3.5);
  std::vector<std::int64_t> v{1, 2};
  comm.sum_all(v);
  EXPECT_EQ(v[1], 2);
  EXPECT_EQ(comm.decomposition(), nullptr);
  // The one rank is its own neighbour both ways.
  const std::vector<double> up{1.0, 2.0}, down{3.0};
  std::vector<double> from_down, from_up;
  comm.exchange_with_neighbours(up, down, from_down, from_up);
  EXPECT_EQ(from_down, up);
  EXPECT_EQ(from_up, down);
  EXPECT_EQ(comm.all_to_all({{4.0, 5.0}}), (std::vector<double>{4.0, 5.0}));
}

}  // namespace
}  // namespace granwave
