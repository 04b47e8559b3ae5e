#pragma once
// Rows of per-particle (or per-contact) data gathered from all ranks onto rank 0 and
// ordered by their integer key (ints[0], ints[1]), so that what a run file records does
// not depend on the decomposition.
#include <cstdint>
#include <vector>

#include "granwave/domain/communicator.hpp"

namespace granwave {

struct Table {
  int n_ints = 0, n_doubles = 0;  // per row
  std::vector<std::int64_t> ints;
  std::vector<double> doubles;

  std::size_t rows() const { return n_ints ? ints.size() / n_ints : 0; }
  void add_row(std::initializer_list<std::int64_t> i, std::initializer_list<double> d) {
    ints.insert(ints.end(), i);
    doubles.insert(doubles.end(), d);
  }
};

// Collective. Rank 0 receives every rank's rows sorted by key; other ranks get an empty
// table of the same shape.
Table gather_sorted(Communicator& communicator, const Table& local);

}  // namespace granwave
