#include "granwave/simulation/gathered_table.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <utility>

namespace granwave {

namespace {

// Stable, by (ints[0], ints[1]): the order of every table a run file records.
Table sorted_by_key(Table table) {
  const std::size_t n = table.rows();
  const int ni = table.n_ints, nd = table.n_doubles;
  auto key = [&](std::size_t r, int k) { return k < ni ? table.ints[r * ni + k] : 0; };
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return key(a, 0) != key(b, 0) ? key(a, 0) < key(b, 0) : key(a, 1) < key(b, 1);
  });
  if (std::is_sorted(order.begin(), order.end())) return table;
  Table sorted{ni, nd, {}, {}};
  sorted.ints.reserve(table.ints.size());
  sorted.doubles.reserve(table.doubles.size());
  for (std::size_t r : order) {
    sorted.ints.insert(sorted.ints.end(), table.ints.begin() + r * ni,
                       table.ints.begin() + (r + 1) * ni);
    sorted.doubles.insert(sorted.doubles.end(), table.doubles.begin() + r * nd,
                          table.doubles.begin() + (r + 1) * nd);
  }
  return sorted;
}

}  // namespace

Table gather_sorted(Communicator& comm, const Table& local) {
  Table all{local.n_ints, local.n_doubles, comm.gather_to_root(local.ints),
            comm.gather_to_root(local.doubles)};
  if (comm.rank() != 0 || all.rows() < 2) return all;
  return sorted_by_key(std::move(all));
}

Table share_sorted(Communicator& comm, const Table& local, RowWindow& window) {
  if (comm.size() == 1) {
    window = RowWindow{};
    return sorted_by_key(local);
  }
  Table mine = sorted_by_key(local);
  // Rows and first and last key of every rank: one fixed-size exact reduction.
  const int ranks = comm.size(), me = comm.rank();
  std::vector<std::int64_t> shape(3 * static_cast<std::size_t>(ranks), 0);
  const std::size_t rows = mine.rows();
  shape[3 * me] = static_cast<std::int64_t>(rows);
  if (rows > 0) {
    shape[3 * me + 1] = mine.ints.front();
    shape[3 * me + 2] = mine.ints[(rows - 1) * mine.n_ints];
  }
  comm.sum_all(shape);
  std::int64_t total = 0, before = 0;
  bool ascending = true;
  std::int64_t last = std::numeric_limits<std::int64_t>::min();
  bool any = false;
  for (int r = 0; r < ranks; ++r) {
    const std::int64_t n = shape[3 * r];
    if (r < me) before += n;
    total += n;
    if (n == 0) continue;
    // Rows of one key (an owner's contact entries) never span ranks: strictly ascending.
    if (any && shape[3 * r + 1] <= last) ascending = false;
    last = shape[3 * r + 2];
    any = true;
  }
  if (ascending) {
    window = RowWindow{before, total};
    return mine;
  }
  // Every rank sees the same shape, so every rank takes this branch.
  Table all = gather_sorted(comm, mine);
  window = RowWindow{me == 0 ? 0 : total, total};
  return all;
}

}  // namespace granwave
