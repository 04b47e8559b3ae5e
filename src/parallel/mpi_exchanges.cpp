// MpiCommunicator's plain exchanges of numbers: gathers, all-to-all and the point-to-point
// exchange with the ring neighbours (which migration and the halo rebuild use too). What the
// numbers mean is the caller's (e.g. the layer reducer's); each collective is preceded by
// the debug jitter hook.
#include <numeric>
#include <tuple>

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
  return mpi_detail::all_to_all(comm_, blocks, exchange_counts_.general);
}

void MpiCommunicator::exchange_with_neighbours(std::span<const double> to_up,
                                               std::span<const double> to_down,
                                               std::vector<double>& from_down,
                                               std::vector<double>& from_up) {
  mpi_detail::exchange_on_ring(comm_, mpi_detail::Ring::of(rank_, size_),
                               tag(MessageTag::to_upper_rank), tag(MessageTag::to_lower_rank),
                               to_up, to_down, from_down, from_up,
                               exchange_counts_.neighbour_exchange);
}

void mpi_detail::exchange_on_ring(MPI_Comm comm, const Ring& ring, int up_tag, int down_tag,
                                  std::span<const double> to_up, std::span<const double> to_down,
                                  std::vector<double>& from_down, std::vector<double>& from_up,
                                  ExchangeCounts::Traffic& traffic) {
  const int up = ring.up, down = ring.down;
  long long send_up = static_cast<long long>(to_up.size()),
            send_down = static_cast<long long>(to_down.size()), n_from_down = 0, n_from_up = 0;
  MPI_Request requests[4];
  debug_jitter();
  MPI_Irecv(&n_from_down, 1, MPI_LONG_LONG, down, up_tag, comm, &requests[0]);
  MPI_Irecv(&n_from_up, 1, MPI_LONG_LONG, up, down_tag, comm, &requests[1]);
  MPI_Isend(&send_up, 1, MPI_LONG_LONG, up, up_tag, comm, &requests[2]);
  MPI_Isend(&send_down, 1, MPI_LONG_LONG, down, down_tag, comm, &requests[3]);
  MPI_Waitall(4, requests, MPI_STATUSES_IGNORE);
  traffic.messages += 2;
  traffic.bytes += 2 * static_cast<std::int64_t>(sizeof(long long));
  from_down.resize(static_cast<std::size_t>(n_from_down));
  from_up.resize(static_cast<std::size_t>(n_from_up));
  int n = 0;
  debug_jitter();
  if (n_from_down > 0)
    MPI_Irecv(from_down.data(), static_cast<int>(n_from_down), MPI_DOUBLE, down, up_tag, comm,
              &requests[n++]);
  if (n_from_up > 0)
    MPI_Irecv(from_up.data(), static_cast<int>(n_from_up), MPI_DOUBLE, up, down_tag, comm,
              &requests[n++]);
  for (const auto& [data, count, to, to_tag] :
       {std::tuple(to_up.data(), send_up, up, up_tag),
        std::tuple(to_down.data(), send_down, down, down_tag)}) {
    if (count == 0) continue;
    MPI_Isend(data, static_cast<int>(count), MPI_DOUBLE, to, to_tag, comm, &requests[n++]);
    ++traffic.messages;
    traffic.bytes += count * static_cast<std::int64_t>(sizeof(double));
  }
  MPI_Waitall(n, requests, MPI_STATUSES_IGNORE);
}

}  // namespace granwave
