#pragma once
// Small typed wrappers over the MPI exchanges of the communicator (private): the general
// all-to-all and the point-to-point exchange with the two ring neighbours, each adding
// what it sent to an ExchangeCounts::Traffic.
#include <mpi.h>

#include <cstdint>
#include <numeric>
#include <span>
#include <vector>

#include "granwave/domain/communicator.hpp"
#include "granwave/domain/debug_jitter.hpp"

namespace granwave::mpi_detail {

template <class T>
MPI_Datatype datatype();
template <>
inline MPI_Datatype datatype<double>() {
  return MPI_DOUBLE;
}
template <>
inline MPI_Datatype datatype<std::int64_t>() {
  return MPI_INT64_T;
}

// Sends blocks[q] to rank q; returns what every rank sent here, concatenated in rank
// order, and how many elements came from each rank.
template <class T>
std::vector<T> all_to_all(MPI_Comm comm, const std::vector<std::vector<T>>& blocks,
                          ExchangeCounts::Traffic& traffic,
                          std::vector<int>* received_counts = nullptr) {
  const int size = static_cast<int>(blocks.size());
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::vector<int> send_counts(size), recv_counts(size), send_displs(size), recv_displs(size);
  for (int q = 0; q < size; ++q) {
    send_counts[q] = static_cast<int>(blocks[q].size());
    if (q == rank || send_counts[q] == 0) continue;
    ++traffic.messages;
    traffic.bytes += static_cast<std::int64_t>(send_counts[q] * sizeof(T));
  }
  debug_jitter();
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm);
  std::exclusive_scan(send_counts.begin(), send_counts.end(), send_displs.begin(), 0);
  std::exclusive_scan(recv_counts.begin(), recv_counts.end(), recv_displs.begin(), 0);
  std::vector<T> send;
  send.reserve(send_displs.back() + send_counts.back());
  for (const auto& b : blocks) send.insert(send.end(), b.begin(), b.end());
  std::vector<T> recv(recv_displs.back() + recv_counts.back());
  debug_jitter();
  MPI_Alltoallv(send.data(), send_counts.data(), send_displs.data(), datatype<T>(), recv.data(),
                recv_counts.data(), recv_displs.data(), datatype<T>(), comm);
  if (received_counts) *received_counts = recv_counts;
  return recv;
}

// The two neighbours of a rank on the periodic ring of slabs along z; with one or two
// ranks both are the same rank.
struct Ring {
  int up = 0;    // rank + 1 (mod size)
  int down = 0;  // rank - 1 (mod size)
  static Ring of(int rank, int size) { return {(rank + 1) % size, (rank + size - 1) % size}; }
  // Whether what came from below comes first in rank order.
  bool down_first() const { return down <= up; }
};

// `to_up` to ring.up on tag `up_tag`, `to_down` to ring.down on `down_tag`; `from_down` and
// `from_up` get what those two sent here (resized): first the counts, then the data. Every
// rank of `comm` must call it. With one rank it sends to itself.
void exchange_on_ring(MPI_Comm comm, const Ring& ring, int up_tag, int down_tag,
                      std::span<const double> to_up, std::span<const double> to_down,
                      std::vector<double>& from_down, std::vector<double>& from_up,
                      ExchangeCounts::Traffic& traffic);

}  // namespace granwave::mpi_detail
