#pragma once
// A record's per-row arrays (per particle or per contact entry), seen as one table, so
// that one routine puts any record's rows where its file wants them. Records are filled
// straight from the particle store and contact list, with their exact sizes: in the common
// case (slabs whose particles stayed home) they then go to the file as they are, and the
// only copy of per-particle data that a write makes is the record itself.
#include <array>
#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "granwave/domain/communicator.hpp"
#include "granwave/io/row_window.hpp"

namespace granwave {

struct RecordColumns {
  struct IntColumn {
    std::variant<std::vector<std::int64_t>*, std::vector<std::int32_t>*, std::vector<std::uint8_t>*>
        values;
    int width = 1;
  };
  struct DoubleColumn {
    std::vector<double>* values;
    int width;  // values per row: 1 for [N], 3 for [N,3]
  };
  // The first two integers of a row are its key (the first integer column may be two wide,
  // as contact pairs): files store rows in key order.
  std::vector<IntColumn> ints;
  std::vector<DoubleColumn> doubles;

  std::size_t rows() const;
};

// Collective. Arranges the rows of `columns` (this rank's, each rank's in key order or
// not) for the run file and returns their window: for a file every rank writes its own rows
// of (`shared`), each rank keeps its rows when they are in key order and the ranks' keys
// ascend with the rank (one fixed-size reduction decides it, alike on every rank);
// otherwise rank 0 receives every rank's rows sorted by key and the others keep none.
// Either way, the rows over all ranks in window order are the whole table in key order.
RowWindow arrange_rows(Communicator& communicator, const RecordColumns& columns, bool shared);

// Collective, one fixed-size reduction. This rank's window of `rows` rows (keys from
// first_key to last_key, in order here or not) in a file all ranks write together, if
// every rank's rows are in order and the keys ascend strictly from rank to rank; else none,
// alike on every rank.
std::optional<RowWindow> ascending_window(Communicator& communicator, std::size_t rows,
                                          std::int64_t first_key, std::int64_t last_key,
                                          bool in_order_here);

// Collective where it reduces. Where this rank's rows of a record can be written as they
// are made, array by array: the whole table on one process whose rows are in order, the
// ascending_window of a file all ranks write together (`shared`); none otherwise (rows
// that wandered, or a file rank 0 writes alone), alike on every rank.
std::optional<RowWindow> streaming_window(Communicator& communicator, bool shared, std::size_t rows,
                                          std::int64_t first_key, std::int64_t last_key,
                                          bool in_order_here);

// Rows [first, first + n) of x, y, z columns as one [n,3] row-major array.
std::vector<double> interleaved(const std::array<std::vector<double>, 3>& xyz, std::size_t n,
                                std::size_t first = 0);

}  // namespace granwave
