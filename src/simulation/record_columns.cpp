#include "granwave/simulation/record_columns.hpp"

#include <limits>
#include <optional>
#include <type_traits>

#include "granwave/simulation/gathered_table.hpp"

namespace granwave {

namespace {

// Value k of row `row` of an integer column.
std::int64_t at(const RecordColumns::IntColumn& column, std::size_t row, int k = 0) {
  return std::visit(
      [&](const auto* values) { return std::int64_t((*values)[row * column.width + k]); },
      column.values);
}

int int_width(const RecordColumns& c) {
  int width = 0;
  for (const auto& i : c.ints) width += i.width;
  return width;
}

// The second integer of a row's key (0 if the row has one integer).
std::int64_t second_key(const RecordColumns& c, std::size_t row) {
  if (c.ints[0].width > 1) return at(c.ints[0], row, 1);
  return c.ints.size() > 1 ? at(c.ints[1], row) : 0;
}

bool in_key_order(const RecordColumns& c) {
  const std::size_t n = c.rows();
  for (std::size_t r = 1; r < n; ++r) {
    const std::int64_t a = at(c.ints[0], r - 1), b = at(c.ints[0], r);
    if (a > b || (a == b && second_key(c, r - 1) > second_key(c, r))) return false;
  }
  return true;
}

Table to_table(const RecordColumns& c) {
  const std::size_t n = c.rows();
  Table t{int_width(c), 0, {}, {}};
  for (const auto& d : c.doubles) t.n_doubles += d.width;
  t.ints.reserve(n * t.n_ints);
  t.doubles.reserve(n * t.n_doubles);
  for (std::size_t r = 0; r < n; ++r) {
    for (const auto& i : c.ints)
      for (int k = 0; k < i.width; ++k) t.ints.push_back(at(i, r, k));
    for (const auto& d : c.doubles)
      for (int k = 0; k < d.width; ++k) t.doubles.push_back((*d.values)[r * d.width + k]);
  }
  return t;
}

void from_table(const Table& t, const RecordColumns& c) {
  const std::size_t n = t.rows();
  int offset = 0;
  for (const auto& i : c.ints) {
    std::visit(
        [&](auto* values) {
          using T = typename std::remove_pointer_t<decltype(values)>::value_type;
          values->resize(n * i.width);
          for (std::size_t r = 0; r < n; ++r)
            for (int k = 0; k < i.width; ++k)
              (*values)[r * i.width + k] = T(t.ints[r * t.n_ints + offset + k]);
        },
        i.values);
    offset += i.width;
  }
  offset = 0;
  for (const auto& d : c.doubles) {
    d.values->resize(n * d.width);
    for (std::size_t r = 0; r < n; ++r)
      for (int k = 0; k < d.width; ++k)
        (*d.values)[r * d.width + k] = t.doubles[r * t.n_doubles + offset + k];
    offset += d.width;
  }
}

}  // namespace

std::optional<RowWindow> ascending_window(Communicator& comm, std::size_t rows,
                                          std::int64_t first_key, std::int64_t last_key,
                                          bool in_order_here) {
  const int ranks = comm.size(), me = comm.rank();
  std::vector<std::int64_t> shape(4 * static_cast<std::size_t>(ranks), 0);
  shape[4 * me] = static_cast<std::int64_t>(rows);
  shape[4 * me + 1] = rows > 0 ? first_key : 0;
  shape[4 * me + 2] = rows > 0 ? last_key : 0;
  shape[4 * me + 3] = in_order_here ? 0 : 1;
  comm.sum_all(shape);
  std::int64_t total = 0, before = 0, last = std::numeric_limits<std::int64_t>::min();
  bool ascending = true, any = false;
  for (int r = 0; r < ranks; ++r) {
    const std::int64_t n = shape[4 * r];
    if (r < me) before += n;
    total += n;
    if (shape[4 * r + 3] != 0) ascending = false;
    if (n == 0) continue;
    // The rows of one key (an owner's contact entries) never span ranks: strictly.
    if (any && shape[4 * r + 1] <= last) ascending = false;
    last = shape[4 * r + 2];
    any = true;
  }
  if (!ascending) return std::nullopt;
  return RowWindow{before, total};
}

std::optional<RowWindow> streaming_window(Communicator& comm, bool shared, std::size_t rows,
                                          std::int64_t first_key, std::int64_t last_key,
                                          bool in_order_here) {
  if (comm.size() == 1) return in_order_here ? std::optional(RowWindow{}) : std::nullopt;
  if (!shared) return std::nullopt;
  return ascending_window(comm, rows, first_key, last_key, in_order_here);
}

std::size_t RecordColumns::rows() const {
  if (ints.empty()) return 0;
  return std::visit([&](const auto* values) { return values->size(); }, ints[0].values) /
         ints[0].width;
}

RowWindow arrange_rows(Communicator& comm, const RecordColumns& columns, bool shared) {
  if (shared && comm.size() > 1)
    if (const auto window = ascending_window(
            comm, columns.rows(), columns.rows() ? at(columns.ints[0], 0) : 0,
            columns.rows() ? at(columns.ints[0], columns.rows() - 1) : 0, in_key_order(columns)))
      return *window;
  if (comm.size() == 1 && in_key_order(columns)) return RowWindow{};
  // The rare case (or a file rank 0 writes alone): the rows go through a table to rank 0.
  Table all = gather_sorted(comm, to_table(columns));
  from_table(all, columns);
  if (!shared || comm.size() == 1) return RowWindow{};
  const auto total = static_cast<std::int64_t>(comm.rank() == 0 ? all.rows() : 0);
  std::vector<std::int64_t> n{total};
  comm.sum_all(n);
  return RowWindow{comm.rank() == 0 ? 0 : n[0], n[0]};
}

std::vector<double> interleaved(const std::array<std::vector<double>, 3>& xyz, std::size_t n,
                                std::size_t first) {
  std::vector<double> out(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) out[3 * i + d] = xyz[d][first + i];
  return out;
}

}  // namespace granwave
