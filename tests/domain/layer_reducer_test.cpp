// The layer reducer on one process against a plain sum per layer in id order, bit for bit
// (its decomposition-independent order on several ranks is tests/parallel/layer_sums_test).
#include "granwave/domain/layer_reducer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "granwave/domain/communicator.hpp"

namespace granwave {
namespace {

constexpr int kWidth = 3, kLayers = 7, kParticles = 200;

// Values of many magnitudes, so that a sum in another order gives other bits.
double value(int i, int k) {
  return std::ldexp(std::sin(0.9 * i + 0.4 * k), (i * 11 + k * 5) % 50 - 25);
}

struct Rows {
  std::vector<double> rows;
  std::vector<std::int32_t> layer;
  std::vector<GlobalId> id;
  Rows() {
    for (int i = 0; i < kParticles; ++i) {
      id.push_back(i);
      layer.push_back((i * 5 + i / 9) % kLayers);
      for (int k = 0; k < kWidth; ++k) rows.push_back(value(i, k));
    }
  }
};

// The plain meaning, written out: each layer's rows added in increasing id.
std::vector<double> plain_sums(const Rows& r, bool reversed) {
  std::vector<double> sums(kLayers * kWidth, 0.0);
  for (int n = 0; n < kParticles; ++n) {
    const int i = reversed ? kParticles - 1 - n : n;
    for (int k = 0; k < kWidth; ++k) sums[r.layer[i] * kWidth + k] += r.rows[i * kWidth + k];
  }
  return sums;
}

TEST(LayerReducer, OneProcessSumsEveryLayerInIdOrder) {
  SerialCommunicator comm;
  const Rows r;
  const std::vector<double> expected = plain_sums(r, false);
  // The data tell the orders apart, so the comparisons below can fail.
  ASSERT_NE(expected, plain_sums(r, true));

  EXPECT_EQ(home_layers(comm, kLayers).first, 0);
  EXPECT_EQ(home_layers(comm, kLayers).end, kLayers);
  LayerReducer reducer;
  std::vector<std::int64_t> counters{3, 4};
  std::vector<double> home{1.0, 2.0};  // overwritten, whatever was there
  reducer.home_layer_sums(comm, r.rows, kWidth, r.layer, r.id, kLayers, counters, home);
  EXPECT_EQ(home, expected);
  EXPECT_EQ(counters, (std::vector<std::int64_t>{3, 4}));  // one rank: sums are the values
  EXPECT_EQ(reducer.layer_sums(comm, r.rows, kWidth, r.layer, r.id, kLayers), expected);
  EXPECT_EQ(layer_sums(comm, r.rows, kWidth, r.layer, r.id, kLayers), expected);
  EXPECT_EQ(sum_rows_by_layer(r.rows, kWidth, r.layer, kLayers), expected);
}

TEST(LayerReducer, EmptyLayersSumToZero) {
  SerialCommunicator comm;
  const std::vector<double> rows{1.0, 10.0, 2.0, 20.0, 4.0, 40.0};
  const std::vector<std::int32_t> layer{1, 0, 1};
  const std::vector<GlobalId> id{0, 1, 2};
  EXPECT_EQ(layer_sums(comm, rows, 2, layer, id, 3),
            (std::vector<double>{2.0, 20.0, 5.0, 50.0, 0.0, 0.0}));
}

TEST(LayerReducer, OneProcessGatherIsACopy) {
  SerialCommunicator comm;
  LayerReducer reducer;
  const std::vector<double> block{1.0, 2.0, 3.0, 4.0, 5.0, 6.0};  // 2 rows x 3 layers
  std::vector<double> all;
  reducer.gather_layers_to_root(comm, block, 2, 3, all);
  EXPECT_EQ(all, block);
}

}  // namespace
}  // namespace granwave
