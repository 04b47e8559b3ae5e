// Migration of particles between slabs and the halo of ghosts.
#include <algorithm>
#include <unordered_map>

#include "granwave/domain/debug_jitter.hpp"
#include "granwave/parallel/message_tags.hpp"
#include "granwave/parallel/mpi_communicator.hpp"
#include "mpi_exchange.hpp"

namespace granwave {

namespace {

constexpr int kInts = 4;  // id, layer, fixed, contact entries

void pack_particle(const ParticleStore& p, std::size_t i, std::vector<double>& doubles,
                   std::vector<std::int64_t>& ints, std::int64_t entries) {
  for (const auto* column : p.double_columns()) doubles.push_back((*column)[i]);
  ints.insert(ints.end(), {p.id[i], p.layer[i], p.fixed[i], entries});
}

// Appends particle k of a received batch to `store` (as owned or as ghost).
void unpack_particle(ParticleStore& store, const std::vector<double>& doubles,
                     const std::vector<std::int64_t>& ints, std::size_t k, bool owned) {
  ParticleStore one;
  ParticleSpec spec;
  spec.id = ints[kInts * k];
  spec.layer = static_cast<std::int32_t>(ints[kInts * k + 1]);
  spec.fixed = ints[kInts * k + 2] != 0;
  one.add_local(spec);
  const auto columns = one.double_columns();
  for (int c = 0; c < ParticleStore::kDoubleColumns; ++c)
    (*columns[c])[0] = doubles[k * ParticleStore::kDoubleColumns + c];
  if (owned)
    store.add_local_from(one, 0);
  else
    store.add_ghost_from(one, 0);
}

}  // namespace

void MpiCommunicator::migrate_and_rebuild_halo(ParticleStore& particles, ContactList& contacts) {
  particles.clear_ghosts();
  migrate(particles, contacts);
  rebuild_halo(particles);
}

void MpiCommunicator::migrate(ParticleStore& p, ContactList& contacts) {
  const int h = contacts.history_size();
  const int entry_doubles = 3 + h;
  std::unordered_map<GlobalId, std::size_t> owner_of_id;
  for (std::size_t o = 0; o < contacts.n_owners(); ++o) owner_of_id[contacts.owner_id[o]] = o;

  std::vector<std::vector<double>> doubles(size_), entry_values(size_);
  std::vector<std::vector<std::int64_t>> ints(size_), entry_keys(size_);
  std::vector<std::uint8_t> stay(p.n_local(), 1);
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    const int q = owner_of(p.r[2][i]);
    if (q == rank_) continue;
    stay[i] = 0;
    const auto it = owner_of_id.find(p.id[i]);
    const std::size_t begin = it == owner_of_id.end() ? 0 : contacts.begin(it->second);
    const std::size_t end = it == owner_of_id.end() ? 0 : contacts.end(it->second);
    pack_particle(p, i, doubles[q], ints[q], static_cast<std::int64_t>(end - begin));
    for (std::size_t k = begin; k < end; ++k) {
      entry_keys[q].insert(entry_keys[q].end(), {contacts.partner_id[k], contacts.touching[k]});
      for (int d = 0; d < 3; ++d) entry_values[q].push_back(contacts.shift[d][k]);
      entry_values[q].insert(entry_values[q].end(), contacts.history.begin() + k * h,
                             contacts.history.begin() + (k + 1) * h);
    }
  }
  const std::vector<double> in_doubles = mpi_detail::all_to_all(comm_, doubles);
  const std::vector<std::int64_t> in_ints = mpi_detail::all_to_all(comm_, ints);
  const std::vector<double> in_values = mpi_detail::all_to_all(comm_, entry_values);
  const std::vector<std::int64_t> in_keys = mpi_detail::all_to_all(comm_, entry_keys);

  // The contact entries that travel on: those of the particles that stay, then those of
  // the arrivals. Owner order is free, the next neighbour build matches by ids.
  std::vector<GlobalId> owners;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    if (stay[i]) owners.push_back(p.id[i]);
  const std::size_t arrivals = in_ints.size() / kInts;
  for (std::size_t k = 0; k < arrivals; ++k) owners.push_back(in_ints[kInts * k]);
  ContactList carried(h);
  carried.reset(owners);
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    if (!stay[i]) continue;
    const auto it = owner_of_id.find(p.id[i]);
    if (it != owner_of_id.end())
      for (std::size_t k = contacts.begin(it->second); k < contacts.end(it->second); ++k) {
        carried.add_saved_partner_from(contacts, k);
      }
    carried.close_owner();
  }
  std::size_t entry = 0;
  for (std::size_t k = 0; k < arrivals; ++k) {
    for (std::int64_t e = 0; e < in_ints[kInts * k + 3]; ++e, ++entry) {
      const double* v = in_values.data() + entry * entry_doubles;
      carried.add_saved_partner(in_keys[2 * entry], {v[0], v[1], v[2]},
                                static_cast<std::uint8_t>(in_keys[2 * entry + 1]), v + 3);
    }
    carried.close_owner();
  }
  contacts = std::move(carried);

  p.keep_locals(stay);
  for (std::size_t k = 0; k < arrivals; ++k) unpack_particle(p, in_doubles, in_ints, k, true);
  p.sort_locals_by_id();
}

void MpiCommunicator::rebuild_halo(ParticleStore& p) {
  // What each rank needs from this one: its halo ranges owned here, by wrapped z.
  std::vector<std::vector<double>> doubles(size_), shifts(size_);
  std::vector<std::vector<std::int64_t>> ints(size_);
  halo_send_.assign(size_, {});
  for (int q = 0; q < size_; ++q)
    for (const HaloRange& range :
         halo_ranges(*decomposition_, q, halo_width_, box_.periodic[2], box_.lo.z, box_.hi.z)) {
      if (range.from_rank != rank_) continue;
      for (std::size_t i = 0; i < p.n_local(); ++i) {
        const double z = box_.wrap(2, p.r[2][i]);
        if (z < range.z_lo || z >= range.z_hi) continue;
        halo_send_[q].push_back(static_cast<std::uint32_t>(i));
        pack_particle(p, i, doubles[q], ints[q], 0);
        shifts[q].push_back(range.image_shift);
      }
    }
  const std::vector<double> in_doubles = mpi_detail::all_to_all(comm_, doubles);
  const std::vector<std::int64_t> in_ints = mpi_detail::all_to_all(comm_, ints);
  const std::vector<double> in_shifts = mpi_detail::all_to_all(comm_, shifts, &halo_receive_);
  binning_.ghost_z_shift = in_shifts;
  for (std::size_t k = 0; k < in_shifts.size(); ++k)
    unpack_particle(p, in_doubles, in_ints, k, false);
}

void MpiCommunicator::update_halo(ParticleStore& p) {
  // Positions, velocities and spins of the same particles as at the last rebuild, only
  // between ranks that exchange ghosts.
  constexpr int kValues = 9;
  std::vector<MPI_Request> requests;
  std::vector<std::vector<double>> outgoing(size_);
  debug_jitter();
  for (int q = 0; q < size_; ++q) {
    if (halo_send_[q].empty()) continue;
    auto& buffer = outgoing[q];
    buffer.reserve(halo_send_[q].size() * kValues);
    for (std::uint32_t i : halo_send_[q])
      for (const auto* group : {&p.r, &p.v, &p.w})
        for (int d = 0; d < 3; ++d) buffer.push_back((*group)[d][i]);
    requests.emplace_back();
    MPI_Isend(buffer.data(), static_cast<int>(buffer.size()), MPI_DOUBLE, q,
              tag(MessageTag::halo_update), comm_, &requests.back());
  }
  std::vector<double> incoming(p.n_ghost() * kValues);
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
