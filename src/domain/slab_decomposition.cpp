#include "granwave/domain/slab_decomposition.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace granwave {

SlabDecomposition::SlabDecomposition(const std::vector<std::int64_t>& particles_per_layer,
                                     const std::vector<double>& layer_z, double box_z_lo,
                                     double box_z_hi, int ranks) {
  const int layers = static_cast<int>(particles_per_layer.size());
  if (ranks < 1) throw std::invalid_argument("SlabDecomposition: ranks must be >= 1");
  if (layers < ranks) throw std::invalid_argument("SlabDecomposition: fewer layers than ranks");
  if (static_cast<int>(layer_z.size()) != layers)
    throw std::invalid_argument("SlabDecomposition: layer_z size mismatch");

  const std::int64_t total =
      std::accumulate(particles_per_layer.begin(), particles_per_layer.end(), std::int64_t{0});
  // Rank r starts at the first layer where the running count reaches r/P of the total,
  // but never leaves a later rank without a layer.
  std::vector<int> first(ranks + 1, layers);
  first[0] = 0;
  std::int64_t running = 0;
  int rank = 1;
  for (int l = 0; l < layers && rank < ranks; ++l) {
    running += particles_per_layer[l];
    const int next = l + 1;
    const bool share_reached = running * ranks >= total * rank;
    const bool must_start = layers - next <= ranks - rank;
    if ((share_reached || must_start) && next > first[rank - 1]) first[rank++] = next;
  }
  for (int r = 0; r < ranks; ++r) {
    Slab s;
    s.first_layer = first[r];
    s.end_layer = first[r + 1];
    s.z_lo = r == 0 ? box_z_lo : 0.5 * (layer_z[s.first_layer - 1] + layer_z[s.first_layer]);
    s.z_hi = r == ranks - 1 ? box_z_hi : 0.5 * (layer_z[s.end_layer - 1] + layer_z[s.end_layer]);
    slabs_.push_back(s);
  }
}

int SlabDecomposition::rank_of_layer(int layer) const {
  for (int r = 0; r < ranks(); ++r)
    if (layer < slabs_[r].end_layer) return r;
  return ranks() - 1;
}

int SlabDecomposition::rank_of_z(double z) const {
  for (int r = 0; r < ranks(); ++r)
    if (z < slabs_[r].z_hi) return r;
  return ranks() - 1;
}

std::vector<std::int64_t> count_per_layer(const std::vector<std::int32_t>& layer, int n_layers) {
  std::vector<std::int64_t> counts(n_layers, 0);
  for (std::int32_t l : layer) ++counts.at(l);
  return counts;
}

std::vector<HaloRange> halo_ranges(const SlabDecomposition& decomposition, int rank, double width,
                                   bool periodic_z, double box_z_lo, double box_z_hi) {
  const Slab& own = decomposition.slab(rank);
  const double length = box_z_hi - box_z_lo;
  const double wanted[2][2] = {{own.z_lo - width, own.z_lo}, {own.z_hi, own.z_hi + width}};
  std::vector<HaloRange> out;
  for (const auto& interval : wanted) {
    for (double shift : {0.0, -length, length}) {
      if (shift != 0.0 && !periodic_z) continue;
      // Particles at z appear at z + shift; so we need z in interval - shift.
      const double lo = interval[0] - shift, hi = interval[1] - shift;
      for (int r = 0; r < decomposition.ranks(); ++r) {
        if (r == rank && shift == 0.0) continue;
        const Slab& s = decomposition.slab(r);
        const double a = std::max(lo, s.z_lo), b = std::min(hi, s.z_hi);
        if (a < b) out.push_back({r, a, b, shift});
      }
    }
  }
  return out;
}

}  // namespace granwave
