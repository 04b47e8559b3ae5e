// arrange_rows: the rows every rank writes of one shared file. Where each rank's keys are
// in order and the ranks' keys ascend in rank order each keeps its rows and learns its
// window; where they interleave (particles that wandered past a neighbour's slab) or a
// rank's are out of order, rank 0 takes them all, sorted. Either way the rows in window
// order are the whole table in key order. Run by ctest at 1, 2, 3 and 4 ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <vector>

#include "granwave/parallel/mpi_communicator.hpp"
#include "granwave/simulation/record_columns.hpp"

namespace granwave {
namespace {

// Rows (key, key + 1) -> (key / 8.0), in the order of `keys`.
struct Rows {
  std::vector<std::int64_t> pairs;
  std::vector<double> values;
  RecordColumns columns() { return {{{&pairs, 2}}, {{&values, 1}}}; }
  std::size_t size() const { return values.size(); }
};

Rows rows_of(const std::vector<std::int64_t>& keys) {
  Rows t;
  for (std::int64_t k : keys) {
    t.pairs.insert(t.pairs.end(), {k, k + 1});
    t.values.push_back(k / 8.0);
  }
  return t;
}

// Every rank's rows placed at their window, summed over ranks: the whole table in window
// order, on every rank.
std::vector<std::int64_t> assembled_keys(MpiCommunicator& comm, const Rows& rows,
                                         const RowWindow& window) {
  const std::int64_t total = window.total_or(static_cast<std::int64_t>(rows.size()));
  std::vector<std::int64_t> keys(static_cast<std::size_t>(total), 0);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    keys[window.first + r] = rows.pairs[2 * r];
    EXPECT_EQ(rows.pairs[2 * r + 1], rows.pairs[2 * r] + 1);
    EXPECT_EQ(rows.values[r], rows.pairs[2 * r] / 8.0);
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
  Rows mine = rows_of(keys);
  const RowWindow window = arrange_rows(comm, mine.columns(), true);
  ASSERT_EQ(mine.size(), keys.size());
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
  Rows mine = rows_of(keys);
  const RowWindow window = arrange_rows(comm, mine.columns(), true);
  const std::int64_t total = 3 * ranks;
  if (ranks > 1) {
    EXPECT_EQ(window.total, total);
    EXPECT_EQ(window.first, me == 0 ? 0 : total);
    EXPECT_EQ(static_cast<std::int64_t>(mine.size()), me == 0 ? total : 0);
  }
  const std::vector<std::int64_t> all = assembled_keys(comm, mine, window);
  ASSERT_EQ(static_cast<std::int64_t>(all.size()), total);
  for (std::int64_t i = 0; i < total; ++i) EXPECT_EQ(all[i], i);
}

TEST(SharedRows, RowsOutOfOrderOnOneRankAreSortedOnRankZero) {
  MpiCommunicator comm(MPI_COMM_WORLD);
  const int me = comm.rank(), ranks = comm.size();
  // Slabs that ascend, but the last rank's rows descend.
  std::vector<std::int64_t> keys{10 * me, 10 * me + 1, 10 * me + 2};
  if (me == ranks - 1) std::swap(keys.front(), keys.back());
  Rows mine = rows_of(keys);
  const RowWindow window = arrange_rows(comm, mine.columns(), true);
  const std::vector<std::int64_t> all = assembled_keys(comm, mine, window);
  ASSERT_EQ(static_cast<std::int64_t>(all.size()), 3 * ranks);
  for (std::size_t i = 1; i < all.size(); ++i) EXPECT_LT(all[i - 1], all[i]);
}

TEST(SharedRows, AFileOneRankWritesGetsEveryRowOnRankZero) {
  MpiCommunicator comm(MPI_COMM_WORLD);
  const int me = comm.rank(), ranks = comm.size();
  Rows mine = rows_of({2 * me, 2 * me + 1});
  const RowWindow window = arrange_rows(comm, mine.columns(), false);
  EXPECT_TRUE(window.whole());
  ASSERT_EQ(static_cast<int>(mine.size()), me == 0 ? 2 * ranks : 0);
  for (std::size_t r = 0; r < mine.size(); ++r) EXPECT_EQ(mine.pairs[2 * r], std::int64_t(r));
}

}  // namespace
}  // namespace granwave
