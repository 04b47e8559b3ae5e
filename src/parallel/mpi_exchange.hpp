#pragma once
// Small typed wrappers over MPI collectives used by the communicator (private).
#include <mpi.h>

#include <cstdint>
#include <numeric>
#include <vector>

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
                          std::vector<int>* received_counts = nullptr) {
  const int size = static_cast<int>(blocks.size());
  std::vector<int> send_counts(size), recv_counts(size), send_displs(size), recv_displs(size);
  for (int q = 0; q < size; ++q) send_counts[q] = static_cast<int>(blocks[q].size());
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

}  // namespace granwave::mpi_detail
