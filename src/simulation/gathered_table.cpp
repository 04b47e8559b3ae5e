#include "granwave/simulation/gathered_table.hpp"

#include <algorithm>
#include <numeric>

namespace granwave {

Table gather_sorted(Communicator& comm, const Table& local) {
  Table all{local.n_ints, local.n_doubles, comm.gather_to_root(local.ints),
            comm.gather_to_root(local.doubles)};
  if (comm.rank() != 0 || all.rows() < 2) return all;
  const std::size_t n = all.rows();
  const int ni = all.n_ints, nd = all.n_doubles;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto key = [&](std::size_t r, int k) { return k < ni ? all.ints[r * ni + k] : 0; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return key(a, 0) != key(b, 0) ? key(a, 0) < key(b, 0) : key(a, 1) < key(b, 1);
  });
  Table sorted{ni, nd, {}, {}};
  sorted.ints.reserve(all.ints.size());
  sorted.doubles.reserve(all.doubles.size());
  for (std::size_t r : order) {
    sorted.ints.insert(sorted.ints.end(), all.ints.begin() + r * ni,
                       all.ints.begin() + (r + 1) * ni);
    sorted.doubles.insert(sorted.doubles.end(), all.doubles.begin() + r * nd,
                          all.doubles.begin() + (r + 1) * nd);
  }
  return sorted;
}

}  // namespace granwave
