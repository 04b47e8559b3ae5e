#include "granwave/parallel/mpi_communicator.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "granwave/domain/debug_jitter.hpp"
#include "mpi_exchange.hpp"

namespace granwave {

MpiCommunicator::MpiCommunicator(MPI_Comm comm, bool owned) : comm_(comm), owned_(owned) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  MPI_Comm_dup(comm_, &failure_comm_);
}

MpiCommunicator::~MpiCommunicator() {
  MPI_Comm_free(&failure_comm_);
  if (owned_) MPI_Comm_free(&comm_);
}

int MpiCommunicator::count_failed_ranks(bool failed, double wait_seconds) {
  // A reduction that may give up: the ranks that failed alike and those that finished all
  // come here; a rank waiting in a collective on comm_ never does, and then only an abort
  // ends the job.
  int mine = failed ? 1 : 0, count = 0;
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Iallreduce(&mine, &count, 1, MPI_INT, MPI_SUM, failure_comm_, &request);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_seconds);
  for (;;) {
    int done = 0;
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return count;
    if (wait_seconds >= 0.0 && std::chrono::steady_clock::now() >= deadline) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

std::unique_ptr<Communicator> MpiCommunicator::split(int color) {
  MPI_Comm group = MPI_COMM_NULL;
  debug_jitter();
  MPI_Comm_split(comm_, color, rank_, &group);
  int size = 1;
  MPI_Comm_size(group, &size);
  if (size == 1) {
    MPI_Comm_free(&group);
    return std::make_unique<SerialCommunicator>();
  }
  return std::make_unique<MpiCommunicator>(group, true);
}

int MpiCommunicator::owner_of(double z) const { return decomposition_->rank_of_z(box_.wrap(2, z)); }

void MpiCommunicator::distribute(ParticleStore& particles, ContactList* contacts, const Box& box,
                                 const std::vector<double>& layer_z,
                                 const std::vector<std::int64_t>& particles_per_layer,
                                 double halo_width) {
  box_ = box;
  halo_width_ = halo_width;
  decomposition_.emplace(particles_per_layer, layer_z, box.lo.z, box.hi.z, size_);
  halo_beyond_ring_ = false;
  for (int q = 0; q < size_; ++q) {
    const mpi_detail::Ring ring = mpi_detail::Ring::of(q, size_);
    for (const HaloRange& range :
         halo_ranges(*decomposition_, q, halo_width, box.periodic[2], box.lo.z, box.hi.z))
      if (range.from_rank != ring.up && range.from_rank != ring.down) halo_beyond_ring_ = true;
  }
  std::vector<std::uint8_t> keep(particles.n_local());
  for (std::size_t i = 0; i < particles.n_local(); ++i)
    keep[i] = owner_of(particles.r[2][i]) == rank_;
  particles.clear_ghosts();
  particles.keep_locals(keep);
  if (contacts) {
    // Keep the entries of the particles kept (their owners stay known by id).
    ContactList kept(contacts->history_size());
    std::vector<GlobalId> owners(particles.id.begin(), particles.id.end());
    std::sort(owners.begin(), owners.end());
    kept.reset(owners);
    std::size_t o = 0;
    for (GlobalId owner : owners) {
      while (o < contacts->n_owners() && contacts->owner_id[o] < owner) ++o;
      if (o < contacts->n_owners() && contacts->owner_id[o] == owner)
        for (std::size_t k = contacts->begin(o); k < contacts->end(o); ++k) {
          kept.add_saved_partner_from(*contacts, k);
        }
      kept.close_owner();
    }
    *contacts = std::move(kept);
  }
}

double MpiCommunicator::max_all(double value) {
  double out = value;
  debug_jitter();
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return out;
}

void MpiCommunicator::sum_all(std::span<std::int64_t> values) {
  debug_jitter();
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_INT64_T, MPI_SUM,
                comm_);
}

}  // namespace granwave
