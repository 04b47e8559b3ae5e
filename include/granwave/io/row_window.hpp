#pragma once
// Which rows of a per-particle or per-contact table a record holds: the whole table (one
// writer), or rows [first, first + held) of `total` when every rank writes its own rows of
// one shared file.
#include <cstdint>

namespace granwave {

struct RowWindow {
  std::int64_t first = 0;
  std::int64_t total = -1;  // -1: the record holds the whole table

  bool whole() const { return total < 0; }
  std::int64_t total_or(std::int64_t held) const { return whole() ? held : total; }
};

}  // namespace granwave
