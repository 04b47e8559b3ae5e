#include "granwave/parallel/mpi_communicator.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "mpi_exchange.hpp"

namespace granwave {

using mpi_detail::all_to_all;

MpiCommunicator::MpiCommunicator(MPI_Comm comm, bool owned) : comm_(comm), owned_(owned) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

MpiCommunicator::~MpiCommunicator() {
  if (owned_) MPI_Comm_free(&comm_);
}

std::unique_ptr<Communicator> MpiCommunicator::split(int color) {
  MPI_Comm group = MPI_COMM_NULL;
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
                                 const std::vector<double>& layer_z, double halo_width) {
  box_ = box;
  halo_width_ = halo_width;
  std::vector<std::int64_t> per_layer(layer_z.size(), 0);
  for (std::size_t i = 0; i < particles.n_local(); ++i) ++per_layer[particles.layer[i]];
  decomposition_.emplace(per_layer, layer_z, box.lo.z, box.hi.z, size_);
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
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return out;
}

void MpiCommunicator::sum_all(std::span<std::int64_t> values) {
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_INT64_T, MPI_SUM,
                comm_);
}

std::vector<double> MpiCommunicator::layer_sums(std::span<const double> rows, int width,
                                                std::span<const std::int32_t> layer,
                                                std::span<const GlobalId> id, int n_layers) {
  // Every layer is summed by its home rank (the one whose slab holds it in the
  // decomposition) over all its particles in increasing id. Particles that migrated away
  // send their rows home; without such strays this is the serial sum of the home slab.
  std::vector<std::vector<double>> away(size_);
  std::vector<std::vector<std::int64_t>> away_keys(size_);
  std::vector<std::size_t> home_rows;
  for (std::size_t i = 0; i < layer.size(); ++i) {
    const int home = decomposition_->rank_of_layer(layer[i]);
    if (home == rank_) {
      home_rows.push_back(i);
      continue;
    }
    away[home].insert(away[home].end(), rows.begin() + i * width, rows.begin() + (i + 1) * width);
    away_keys[home].insert(away_keys[home].end(), {id[i], layer[i]});
  }
  const std::vector<double> strays = all_to_all(comm_, away);
  const std::vector<std::int64_t> stray_keys = all_to_all(comm_, away_keys);

  const Slab& slab = decomposition_->slab(rank_);
  const int first = slab.first_layer, count = slab.end_layer - slab.first_layer;
  std::vector<double> own(static_cast<std::size_t>(count) * width, 0.0);
  auto add = [&](int l, const double* row) {
    double* target = own.data() + static_cast<std::size_t>(l - first) * width;
    for (int k = 0; k < width; ++k) target[k] += row[k];
  };
  if (stray_keys.empty()) {
    for (std::size_t i : home_rows) add(layer[i], rows.data() + i * width);
  } else {
    struct Entry {
      GlobalId id;
      int layer;
      const double* row;
    };
    std::vector<Entry> entries;
    for (std::size_t i : home_rows) entries.push_back({id[i], layer[i], rows.data() + i * width});
    for (std::size_t k = 0; k < stray_keys.size() / 2; ++k)
      entries.push_back(
          {stray_keys[2 * k], static_cast<int>(stray_keys[2 * k + 1]), strays.data() + k * width});
    std::sort(entries.begin(), entries.end(),
              [](const Entry& a, const Entry& b) { return a.id < b.id; });
    for (const Entry& e : entries) add(e.layer, e.row);
  }
  // Every rank gets all layers: copies of the home blocks, never sums, so the bits are
  // those of the home rank.
  std::vector<int> counts(size_), displs(size_);
  for (int q = 0; q < size_; ++q) {
    const Slab& s = decomposition_->slab(q);
    counts[q] = (s.end_layer - s.first_layer) * width;
    displs[q] = s.first_layer * width;
  }
  std::vector<double> all(static_cast<std::size_t>(n_layers) * width);
  MPI_Allgatherv(own.data(), static_cast<int>(own.size()), MPI_DOUBLE, all.data(), counts.data(),
                 displs.data(), MPI_DOUBLE, comm_);
  return all;
}

template <class T>
static std::vector<T> gather_impl(MPI_Comm comm, int rank, int size, std::span<const T> values) {
  int n = static_cast<int>(values.size());
  std::vector<int> counts(size), displs(size);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  std::vector<T> out;
  if (rank == 0) {
    std::exclusive_scan(counts.begin(), counts.end(), displs.begin(), 0);
    out.resize(displs.back() + counts.back());
  }
  MPI_Gatherv(values.data(), n, mpi_detail::datatype<T>(), out.data(), counts.data(), displs.data(),
              mpi_detail::datatype<T>(), 0, comm);
  return out;
}

std::vector<double> MpiCommunicator::gather_to_root(std::span<const double> values) {
  return gather_impl(comm_, rank_, size_, values);
}

std::vector<std::int64_t> MpiCommunicator::gather_to_root(std::span<const std::int64_t> values) {
  return gather_impl(comm_, rank_, size_, values);
}

}  // namespace granwave
