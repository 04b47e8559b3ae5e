#include "granwave/simulation/gathered_table.hpp"

#include <algorithm>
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

}  // namespace granwave
