// MpiCommunicator's plain exchanges of numbers: gathers, all-to-all and the point-to-point
// exchange with the ring neighbours. What the numbers mean is the caller's (e.g. the layer
// reducer's); each collective is preceded by the debug jitter hook.
#include <numeric>

#include "granwave/domain/debug_jitter.hpp"
#include "granwave/parallel/message_tags.hpp"
#include "granwave/parallel/mpi_communicator.hpp"
#include "mpi_exchange.hpp"

namespace granwave {

namespace {
template <class T>
std::vector<T> gather_impl(MPI_Comm comm, int rank, int size, std::span<const T> values) {
  int n = static_cast<int>(values.size());
  std::vector<int> counts(size), displs(size);
  debug_jitter();
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  std::vector<T> out;
  if (rank == 0) {
    std::exclusive_scan(counts.begin(), counts.end(), displs.begin(), 0);
    out.resize(displs.back() + counts.back());
  }
  debug_jitter();
  MPI_Gatherv(values.data(), n, mpi_detail::datatype<T>(), out.data(), counts.data(), displs.data(),
              mpi_detail::datatype<T>(), 0, comm);
  return out;
}
}  // namespace

std::vector<double> MpiCommunicator::gather_to_root(std::span<const double> values) {
  return gather_impl(comm_, rank_, size_, values);
}

std::vector<std::int64_t> MpiCommunicator::gather_to_root(std::span<const std::int64_t> values) {
  return gather_impl(comm_, rank_, size_, values);
}

void MpiCommunicator::gather_to_root(std::span<const double> values, std::span<const int> counts,
                                     std::vector<double>& all) {
  displs_.resize(size_);
  std::exclusive_scan(counts.begin(), counts.end(), displs_.begin(), 0);
  if (rank_ == 0)
    all.resize(static_cast<std::size_t>(displs_.back()) + counts.back());
  else
    all.clear();
  debug_jitter();
  MPI_Gatherv(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, all.data(), counts.data(),
              displs_.data(), MPI_DOUBLE, 0, comm_);
}

void MpiCommunicator::all_gather(std::span<const double> values, std::span<const int> counts,
                                 std::vector<double>& all) {
  displs_.resize(size_);
  std::exclusive_scan(counts.begin(), counts.end(), displs_.begin(), 0);
  all.resize(static_cast<std::size_t>(displs_.back()) + counts.back());
  debug_jitter();
  MPI_Allgatherv(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, all.data(),
                 counts.data(), displs_.data(), MPI_DOUBLE, comm_);
}

std::vector<double> MpiCommunicator::all_to_all(const std::vector<std::vector<double>>& blocks) {
  return mpi_detail::all_to_all(comm_, blocks);
}

void MpiCommunicator::exchange_with_neighbours(std::span<const double> to_up,
                                               std::span<const double> to_down,
                                               std::vector<double>& from_down,
                                               std::vector<double>& from_up) {
  const int up = (rank_ + 1) % size_, down = (rank_ + size_ - 1) % size_;
  const int kUp = tag(MessageTag::to_upper_rank), kDown = tag(MessageTag::to_lower_rank);
  long long send_up = static_cast<long long>(to_up.size()),
            send_down = static_cast<long long>(to_down.size()), n_from_down = 0, n_from_up = 0;
  MPI_Request requests[4];
  debug_jitter();
  MPI_Irecv(&n_from_down, 1, MPI_LONG_LONG, down, kUp, comm_, &requests[0]);
  MPI_Irecv(&n_from_up, 1, MPI_LONG_LONG, up, kDown, comm_, &requests[1]);
  MPI_Isend(&send_up, 1, MPI_LONG_LONG, up, kUp, comm_, &requests[2]);
  MPI_Isend(&send_down, 1, MPI_LONG_LONG, down, kDown, comm_, &requests[3]);
  MPI_Waitall(4, requests, MPI_STATUSES_IGNORE);
  from_down.resize(static_cast<std::size_t>(n_from_down));
  from_up.resize(static_cast<std::size_t>(n_from_up));
  int n = 0;
  debug_jitter();
  if (n_from_down > 0)
    MPI_Irecv(from_down.data(), static_cast<int>(n_from_down), MPI_DOUBLE, down, kUp, comm_,
              &requests[n++]);
  if (n_from_up > 0)
    MPI_Irecv(from_up.data(), static_cast<int>(n_from_up), MPI_DOUBLE, up, kDown, comm_,
              &requests[n++]);
  if (send_up > 0)
    MPI_Isend(to_up.data(), static_cast<int>(send_up), MPI_DOUBLE, up, kUp, comm_, &requests[n++]);
  if (send_down > 0)
    MPI_Isend(to_down.data(), static_cast<int>(send_down), MPI_DOUBLE, down, kDown, comm_,
              &requests[n++]);
  MPI_Waitall(n, requests, MPI_STATUSES_IGNORE);
}

}  // namespace granwave
