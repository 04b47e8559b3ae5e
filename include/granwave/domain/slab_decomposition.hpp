#pragma once
// Splitting the bar along z into contiguous slabs of whole layers, one per rank, balanced
// by particle count; and the halo plan saying which z ranges a rank must receive from its
// neighbours. Pure arithmetic: the MPI communicator only executes it.
#include <cstdint>
#include <vector>

namespace granwave {

struct Slab {
  int first_layer = 0;  // inclusive
  int end_layer = 0;    // exclusive
  double z_lo = 0.0;    // particles with z_lo <= z < z_hi (wrapped) belong here
  double z_hi = 0.0;
};

class SlabDecomposition {
 public:
  // particles_per_layer[l] and layer_z[l] (increasing) of all layers; box [z_lo, z_hi).
  SlabDecomposition(const std::vector<std::int64_t>& particles_per_layer,
                    const std::vector<double>& layer_z, double box_z_lo, double box_z_hi,
                    int ranks);

  int ranks() const { return static_cast<int>(slabs_.size()); }
  const Slab& slab(int rank) const { return slabs_[rank]; }
  int rank_of_layer(int layer) const;
  // Owner of a (wrapped) z coordinate.
  int rank_of_z(double z) const;

 private:
  std::vector<Slab> slabs_;
};

// How many of `layer` (each in [0, n_layers)) fall in each layer.
std::vector<std::int64_t> count_per_layer(const std::vector<std::int32_t>& layer, int n_layers);

struct HaloRange {
  int from_rank = -1;  // who owns the particles
  double z_lo = 0.0;   // receive owned particles with z in [z_lo, z_hi) of that rank ...
  double z_hi = 0.0;
  double image_shift = 0.0;  // ... whose periodic image is z + image_shift (0 if none)
};

// The z ranges within `width` of rank's slab, owned by other ranks (or by itself through a
// periodic image when the slab is the only one along z).
std::vector<HaloRange> halo_ranges(const SlabDecomposition& decomposition, int rank, double width,
                                   bool periodic_z, double box_z_lo, double box_z_hi);

}  // namespace granwave
