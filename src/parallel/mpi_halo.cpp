// Migration of particles between slabs and the halo of ghosts. Both go point-to-point to
// the two ring neighbours; only a particle that moved beyond a neighbour's slab (agreed by
// one reduction) or a halo wider than the neighbouring slabs (known from the slabs alone)
// makes all ranks exchange. Either way the arrivals are in the senders' rank order, so the
// two paths give the same stores, ghosts included, in the same order.
#include <algorithm>
#include <bit>
#include <unordered_map>

#include "granwave/domain/debug_jitter.hpp"
#include "granwave/parallel/message_tags.hpp"
#include "granwave/parallel/mpi_communicator.hpp"
#include "mpi_exchange.hpp"
#include "particle_record.hpp"

namespace granwave {

namespace {

// A contact entry after its particle's record: partner id, touching state, shift, history.
constexpr std::size_t kEntryHead = 5;
// A ghost's record and its image shift.
std::size_t ghost_size(const ParticleStore& p) { return particle_record::size_of(p) + 1; }

// Where the records for rank q go: blocks[q] for the general exchange, else blocks[0] for
// the upper and blocks[1] for the lower neighbour (blocks[0] when they are one rank).
std::vector<double>& block_for(std::vector<std::vector<double>>& blocks, bool general,
                               const mpi_detail::Ring& ring, int q) {
  if (general) return blocks[q];
  return blocks[q == ring.up ? 0 : 1];
}

}  // namespace

std::vector<double> MpiCommunicator::exchange_blocks(const std::vector<std::vector<double>>& blocks,
                                                     bool general,
                                                     std::vector<std::size_t>& received) {
  received.assign(size_, 0);
  if (general) {
    std::vector<int> counts;
    std::vector<double> in =
        mpi_detail::all_to_all(comm_, blocks, exchange_counts_.general, &counts);
    std::copy(counts.begin(), counts.end(), received.begin());
    return in;
  }
  const mpi_detail::Ring ring = mpi_detail::Ring::of(rank_, size_);
  std::vector<double> from_down, from_up;
  mpi_detail::exchange_on_ring(comm_, ring, tag(MessageTag::rebuild_to_upper_rank),
                               tag(MessageTag::rebuild_to_lower_rank), blocks[0], blocks[1],
                               from_down, from_up, exchange_counts_.rebuild);
  received[ring.down] += from_down.size();
  received[ring.up] += from_up.size();
  if (!ring.down_first()) std::swap(from_down, from_up);
  from_down.insert(from_down.end(), from_up.begin(), from_up.end());
  return from_down;
}

void MpiCommunicator::migrate_and_rebuild_halo(ParticleStore& particles, ContactList& contacts) {
  ++exchange_counts_.rebuilds;
  particles.clear_ghosts();
  migrate(particles, contacts);
  rebuild_halo(particles);
}

void MpiCommunicator::migrate(ParticleStore& p, ContactList& contacts) {
  const mpi_detail::Ring ring = mpi_detail::Ring::of(rank_, size_);
  std::vector<int> destination(p.n_local());
  std::int64_t beyond_ring = 0;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    const int q = destination[i] = owner_of(p.r[2][i]);
    beyond_ring += q != rank_ && q != ring.up && q != ring.down;
  }
  debug_jitter();
  MPI_Allreduce(MPI_IN_PLACE, &beyond_ring, 1, MPI_INT64_T, MPI_SUM, comm_);
  const bool general = beyond_ring > 0;
  if (general) ++exchange_counts_.general_migrations;

  const int h = contacts.history_size();
  std::unordered_map<GlobalId, std::size_t> owner_of_id;
  for (std::size_t o = 0; o < contacts.n_owners(); ++o) owner_of_id[contacts.owner_id[o]] = o;
  auto entries_of = [&](GlobalId id) {
    const auto it = owner_of_id.find(id);
    if (it == owner_of_id.end()) return std::pair<std::size_t, std::size_t>(0, 0);
    return std::pair(contacts.begin(it->second), contacts.end(it->second));
  };
  std::vector<std::vector<double>> blocks(general ? size_ : 2);
  std::vector<std::uint8_t> stay(p.n_local(), 1);
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    if (destination[i] == rank_) continue;
    stay[i] = 0;
    std::vector<double>& out = block_for(blocks, general, ring, destination[i]);
    const auto [begin, end] = entries_of(p.id[i]);
    particle_record::append(p, i, static_cast<std::int64_t>(end - begin), out);
    for (std::size_t k = begin; k < end; ++k) {
      out.insert(out.end(), {std::bit_cast<double>(contacts.partner_id[k]),
                             std::bit_cast<double>(std::int64_t{contacts.touching[k]})});
      for (int d = 0; d < 3; ++d) out.push_back(contacts.shift(k)[d]);
      out.insert(out.end(), contacts.history.begin() + k * h,
                 contacts.history.begin() + (k + 1) * h);
    }
  }
  std::vector<std::size_t> received;
  const std::vector<double> in = exchange_blocks(blocks, general, received);

  // The contact entries that travel on: those of the particles that stay, then those of
  // the arrivals. Owner order is free, the next neighbour build matches by ids.
  const std::size_t entry_size = kEntryHead + static_cast<std::size_t>(h);
  auto record_size = [&](const double* at) {
    return particle_record::size_of(p) +
           static_cast<std::size_t>(particle_record::following(at)) * entry_size;
  };
  std::vector<GlobalId> owners;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    if (stay[i]) owners.push_back(p.id[i]);
  for (std::size_t at = 0; at < in.size(); at += record_size(in.data() + at))
    owners.push_back(particle_record::id_of(in.data() + at));
  ContactList carried(h);
  carried.reset(owners);
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    if (!stay[i]) continue;
    const auto [begin, end] = entries_of(p.id[i]);
    for (std::size_t k = begin; k < end; ++k) carried.add_saved_partner_from(contacts, k);
    carried.close_owner();
  }
  p.keep_locals(stay);
  for (std::size_t at = 0; at < in.size();) {
    const std::int64_t entries = particle_record::add(in.data() + at, p, true);
    at += particle_record::size_of(p);
    for (std::int64_t e = 0; e < entries; ++e, at += entry_size) {
      const double* v = in.data() + at;
      carried.add_saved_partner(std::bit_cast<GlobalId>(v[0]), {v[2], v[3], v[4]},
                                static_cast<std::uint8_t>(std::bit_cast<std::int64_t>(v[1])),
                                v + kEntryHead);
    }
    carried.close_owner();
  }
  contacts = std::move(carried);
  p.sort_locals_by_id();
}

void MpiCommunicator::rebuild_halo(ParticleStore& p) {
  // What each rank needs from this one: its halo ranges owned here, by wrapped z.
  const bool general = halo_beyond_ring_;
  if (general) ++exchange_counts_.general_halos;
  const mpi_detail::Ring ring = mpi_detail::Ring::of(rank_, size_);
  std::vector<int> receivers;
  if (general) {
    for (int q = 0; q < size_; ++q) receivers.push_back(q);
  } else {
    receivers.push_back(ring.up);
    if (ring.down != ring.up) receivers.push_back(ring.down);
  }
  std::vector<std::vector<double>> blocks(general ? size_ : 2);
  halo_send_.assign(size_, {});
  for (int q : receivers)
    for (const HaloRange& range :
         halo_ranges(*decomposition_, q, halo_width_, box_.periodic[2], box_.lo.z, box_.hi.z)) {
      if (range.from_rank != rank_) continue;
      std::vector<double>& out = block_for(blocks, general, ring, q);
      for (std::size_t i = 0; i < p.n_local(); ++i) {
        const double z = box_.wrap(2, p.r[2][i]);
        if (z < range.z_lo || z >= range.z_hi) continue;
        halo_send_[q].push_back(static_cast<std::uint32_t>(i));
        particle_record::append(p, i, 0, out);
        out.push_back(range.image_shift);
      }
    }
  std::vector<std::size_t> received;
  const std::vector<double> in = exchange_blocks(blocks, general, received);
  halo_receive_.resize(size_);
  for (int q = 0; q < size_; ++q) halo_receive_[q] = static_cast<int>(received[q] / ghost_size(p));
  binning_.ghost_z_shift.clear();
  const std::size_t ghost = ghost_size(p);
  p.reserve(p.size() + in.size() / ghost);
  for (std::size_t at = 0; at < in.size(); at += ghost) {
    particle_record::add(in.data() + at, p, false);
    binning_.ghost_z_shift.push_back(in[at + ghost - 1]);
  }
}

void MpiCommunicator::update_halo(ParticleStore& p) {
  // Positions, velocities and spins of the same particles as at the last rebuild, only
  // between ranks that exchange ghosts.
  constexpr int kValues = 9;
  std::vector<MPI_Request>& requests = halo_update_requests_;
  requests.clear();
  requests.reserve(2 * static_cast<std::size_t>(size_));  // no reallocation below
  halo_update_out_.resize(size_);
  debug_jitter();
  for (int q = 0; q < size_; ++q) {
    if (halo_send_[q].empty()) continue;
    auto& buffer = halo_update_out_[q];
    buffer.clear();
    for (std::uint32_t i : halo_send_[q])
      for (const auto* group : {&p.r, &p.v, &p.w})
        for (int d = 0; d < 3; ++d) buffer.push_back((*group)[d][i]);
    requests.emplace_back();
    MPI_Isend(buffer.data(), static_cast<int>(buffer.size()), MPI_DOUBLE, q,
              tag(MessageTag::halo_update), comm_, &requests.back());
    ++exchange_counts_.halo_update.messages;
    exchange_counts_.halo_update.bytes += static_cast<std::int64_t>(buffer.size() * sizeof(double));
  }
  std::vector<double>& incoming = halo_update_in_;
  incoming.resize(p.n_ghost() * kValues);
  std::size_t offset = 0;
  for (int q = 0; q < size_; ++q) {
    if (halo_receive_[q] == 0) continue;
    requests.emplace_back();
    MPI_Irecv(incoming.data() + offset * kValues, halo_receive_[q] * kValues, MPI_DOUBLE, q,
              tag(MessageTag::halo_update), comm_, &requests.back());
    offset += halo_receive_[q];
  }
  debug_jitter();
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  const std::size_t first_ghost = p.n_local();
  for (std::size_t g = 0; g < p.n_ghost(); ++g) {
    const double* v = incoming.data() + g * kValues;
    int k = 0;
    for (auto* group : {&p.r, &p.v, &p.w})
      for (int d = 0; d < 3; ++d) (*group)[d][first_ghost + g] = v[k++];
  }
}

}  // namespace granwave
