// share_sorted: the rows every rank writes of one shared file. Where the ranks' keys
// ascend in rank order each keeps its rows and learns its window; where they interleave
// (particles that wandered past a neighbour's slab) rank 0 takes them all. Either way the
// rows in window order are gather_sorted's table. Run by ctest at 1, 2, 3 and 4 ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <vector>

#include "granwave/parallel/mpi_communicator.hpp"
#include "granwave/simulation/gathered_table.hpp"

namespace granwave {
namespace {

// Rows (key, key + 1) -> (key / 8.0), added in descending key order so that they need sorting.
Table rows_of(const std::vector<std::int64_t>& keys) {
  Table t{2, 1, {}, {}};
  for (auto k = keys.rbegin(); k != keys.rend(); ++k) t.add_row({*k, *k + 1}, {*k / 8.0});
  return t;
}

// Every rank's rows of `table` placed at their window, summed over ranks: the whole table
// in window order, on every rank.
std::vector<std::int64_t> assembled_keys(MpiCommunicator& comm, const Table& table,
                                         const RowWindow& window) {
  const std::int64_t total = window.total_or(static_cast<std::int64_t>(table.rows()));
  std::vector<std::int64_t> keys(static_cast<std::size_t>(total), 0);
  for (std::size_t r = 0; r < table.rows(); ++r) {
    keys[window.first + r] = table.ints[2 * r];
    EXPECT_EQ(table.ints[2 * r + 1], table.ints[2 * r] + 1);
    EXPECT_EQ(table.doubles[r], table.ints[2 * r] / 8.0);
  }
  if (!window.whole()) comm.sum_all(keys);
  return keys;
}

TEST(SharedRows, AscendingSlabsKeepTheirRowsUnevenAndEmptyOnesIncluded) {
  MpiCommunicator comm(MPI_COMM_WORLD);
  const int me = comm.rank(), ranks = comm.size();
  // Rank r holds r + 1 keys starting at 100 r, but rank 1 of 3 or more holds none.
  std::vector<std::int64_t> keys;
  if (!(ranks >= 3 && me == 1))
    for (int k = 0; k <= me; ++k) keys.push_back(100 * me + k);
  RowWindow window;
  const Table mine = share_sorted(comm, rows_of(keys), window);
  ASSERT_EQ(mine.rows(), keys.size());
  std::int64_t before = 0, total = 0;
  for (int r = 0; r < ranks; ++r) {
    const std::int64_t n = (ranks >= 3 && r == 1) ? 0 : r + 1;
    if (r < me) before += n;
    total += n;
  }
  if (ranks == 1) {
    EXPECT_TRUE(window.whole());
  } else {
    EXPECT_EQ(window.first, before);
    EXPECT_EQ(window.total, total);
  }
  const std::vector<std::int64_t> all = assembled_keys(comm, mine, window);
  ASSERT_EQ(static_cast<std::int64_t>(all.size()), total);
  for (std::size_t i = 1; i < all.size(); ++i) EXPECT_LT(all[i - 1], all[i]);
}

TEST(SharedRows, InterleavedKeysGoToRankZero) {
  MpiCommunicator comm(MPI_COMM_WORLD);
  const int me = comm.rank(), ranks = comm.size();
  std::vector<std::int64_t> keys;
  for (int k = 0; k < 3; ++k) keys.push_back(me + ranks * k);
  RowWindow window;
  const Table mine = share_sorted(comm, rows_of(keys), window);
  const std::int64_t total = 3 * ranks;
  if (ranks > 1) {
    EXPECT_EQ(window.total, total);
    EXPECT_EQ(window.first, me == 0 ? 0 : total);
    EXPECT_EQ(static_cast<std::int64_t>(mine.rows()), me == 0 ? total : 0);
  }
  const std::vector<std::int64_t> all = assembled_keys(comm, mine, window);
  ASSERT_EQ(static_cast<std::int64_t>(all.size()), total);
  for (std::int64_t i = 0; i < total; ++i) EXPECT_EQ(all[i], i);
}

}  // namespace
}  // namespace granwave
