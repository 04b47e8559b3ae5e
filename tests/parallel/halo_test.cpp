// Migration and halo of MpiCommunicator checked ghost by ghost, in the manner of Cabana's
// halo tests: every rank tags its owned particles with its rank, their global id and values
// derived from their position; after migration and the halo rebuild each rank must own
// exactly the particles whose z lies in its slab and hold as ghosts exactly those that the
// slab geometry says it needs (id and periodic image), each carrying its owner's tags.
// Run by ctest at 1, 2, 3 and 4 ranks, on layer counts no rank count above 2 divides.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "granwave/packing/fcc_bar.hpp"
#include "granwave/parallel/mpi_communicator.hpp"

namespace granwave {
namespace {

struct HaloCase {
  int layers;
  bool periodic;
  double width_in_radii;  // halo width; 5 radii reaches past a 3-layer slab
};

// A displacement of up to 0.8 layer spacings, so that many particles cross a slab boundary;
// the end layers of an open bar stay (they are the fixed layers, and never leave the box).
double displacement(const Packing& packing, bool periodic, std::size_t i) {
  const int l = packing.particles.layer[i];
  if (!periodic && (l == 0 || l == packing.n_layers - 1)) return 0.0;
  return 0.8 * packing.layer_spacing * std::sin(1.3 * static_cast<double>(packing.particles.id[i]));
}

double tag_of_position(double z, int k) { return std::cos(1.0e3 * z + k) * (k + 1); }

// Sets velocity = (rank, id, position tag) and spin = position tags of every owned particle.
void tag_owned(ParticleStore& p, int rank, double extra) {
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    p.v[0][i] = rank;
    p.v[1][i] = static_cast<double>(p.id[i]);
    p.v[2][i] = tag_of_position(p.r[2][i], 0) + extra;
    for (int d = 0; d < 3; ++d) p.w[d][i] = tag_of_position(p.r[d][i], d + 1);
  }
}

// What the geometry alone says about one rank: owned ids, and ghosts as (id, image shift).
struct Expected {
  std::vector<GlobalId> owned;
  std::vector<std::pair<GlobalId, double>> ghosts;
  std::vector<int> owner;  // by index of the reference packing
};

Expected expected_for(const Packing& whole, const std::vector<double>& z,
                      const SlabDecomposition& slabs, int rank, double width) {
  const Box& box = whole.box;
  const double length = box.length(2);
  const Slab& own = slabs.slab(rank);
  Expected e;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double wz = box.wrap(2, z[i]);
    const int q = slabs.rank_of_z(wz);
    e.owner.push_back(q);
    const GlobalId id = whole.particles.id[i];
    if (q == rank) e.owned.push_back(id);
    for (double shift : {0.0, -length, length}) {
      if (shift != 0.0 && !box.periodic[2]) continue;
      if (q == rank && shift == 0.0) continue;
      const double at = wz + shift;
      const bool below = at >= own.z_lo - width && at < own.z_lo;
      const bool above = at >= own.z_hi && at < own.z_hi + width;
      if (below || above) e.ghosts.push_back({id, shift});
    }
  }
  std::sort(e.owned.begin(), e.owned.end());
  std::sort(e.ghosts.begin(), e.ghosts.end());
  return e;
}

// Counts (rather than asserts, so that every rank reaches every collective) the ghosts whose
// tags are not their owner's: `owner_rank` and the position tags of the displaced packing.
int wrong_ghost_tags(const ParticleStore& p, const std::vector<int>& owner,
                     const std::vector<double>& z, double extra) {
  int wrong = 0;
  for (std::size_t g = p.n_local(); g < p.size(); ++g) {
    const auto i = static_cast<std::size_t>(p.id[g]);  // ids are indices of the packing
    wrong += p.r[2][g] != z[i];
    wrong += p.v[0][g] != owner[i] || p.v[1][g] != static_cast<double>(p.id[g]);
    wrong += p.v[2][g] != tag_of_position(z[i], 0) + extra;
    for (int d = 0; d < 3; ++d) wrong += p.w[d][g] != tag_of_position(p.r[d][g], d + 1);
  }
  return wrong;
}

void check_halo(const HaloCase& c) {
  MpiCommunicator comm(MPI_COMM_WORLD);
  FccBarSpec spec;
  spec.nx = spec.ny = 2;
  spec.layers = c.layers;
  spec.periodic[2] = c.periodic;
  const Packing whole = build_fcc_bar(spec);
  Packing mine = whole;
  const double width = c.width_in_radii * spec.radius;
  comm.distribute(mine.particles, nullptr, mine.box, mine.layer_z,
                  count_per_layer(mine.particles.layer, mine.n_layers), width);
  const SlabDecomposition& slabs = *comm.decomposition();

  // Every particle moves (its owner moves it), then is tagged by the rank that holds it.
  std::vector<double> z(whole.particles.n_local());
  std::vector<int> first_owner(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) {
    z[i] = whole.particles.r[2][i] + displacement(whole, c.periodic, i);
    first_owner[i] = slabs.rank_of_z(whole.box.wrap(2, whole.particles.r[2][i]));
  }
  ParticleStore& p = mine.particles;
  for (std::size_t i = 0; i < p.n_local(); ++i) p.r[2][i] = z[static_cast<std::size_t>(p.id[i])];
  tag_owned(p, comm.rank(), 0.0);
  ContactList contacts(1);
  comm.migrate_and_rebuild_halo(p, contacts);

  const Expected e = expected_for(whole, z, slabs, comm.rank(), width);
  const std::vector<GlobalId> owned(p.id.begin(), p.id.begin() + p.n_local());
  EXPECT_EQ(owned, e.owned) << "owned ids on rank " << comm.rank();  // ordered by id
  std::vector<std::pair<GlobalId, double>> ghosts;
  const std::vector<double>& shift = comm.binning().ghost_z_shift;
  EXPECT_EQ(shift.size(), p.n_ghost());
  for (std::size_t g = 0; g < p.n_ghost() && g < shift.size(); ++g)
    ghosts.push_back({p.id[p.n_local() + g], shift[g]});
  std::sort(ghosts.begin(), ghosts.end());
  EXPECT_EQ(ghosts, e.ghosts) << "ghosts (id, image shift) on rank " << comm.rank();
  if (comm.size() > 1 || c.periodic) {
    EXPECT_GT(e.ghosts.size(), 0u);  // the test has teeth
  }
  if (comm.size() > 1) {
    EXPECT_NE(first_owner, e.owner);  // some particles migrate
  }
  // The tags of the rebuild are those of the rank that held the particle before migrating.
  EXPECT_EQ(wrong_ghost_tags(p, first_owner, z, 0.0), 0) << "rebuild, rank " << comm.rank();
  // Layers and radii travel with the particles.
  int wrong_columns = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto i = static_cast<std::size_t>(p.id[k]);
    wrong_columns += p.layer[k] != whole.particles.layer[i];
    wrong_columns += p.radius[k] != whole.particles.radius[i];
  }
  EXPECT_EQ(wrong_columns, 0) << "rank " << comm.rank();

  // The halo update carries the owners' new tags to the same ghosts.
  tag_owned(p, comm.rank(), 0.25);
  comm.update_halo(p);
  EXPECT_EQ(wrong_ghost_tags(p, e.owner, z, 0.25), 0) << "update, rank " << comm.rank();

  // Nothing lost, nothing owned twice.
  long long owned_anywhere = static_cast<long long>(p.n_local());
  MPI_Allreduce(MPI_IN_PLACE, &owned_anywhere, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(owned_anywhere, static_cast<long long>(whole.particles.n_local()));
}

TEST(Halo, OpenBarOfThirteenLayers) { check_halo({13, false, 2.2}); }
TEST(Halo, PeriodicBarOfFourteenLayers) { check_halo({14, true, 2.2}); }
TEST(Halo, PeriodicBarOfTwentyTwoLayers) { check_halo({22, true, 2.2}); }
TEST(Halo, OpenBarWithAHaloWiderThanASlab) { check_halo({13, false, 5.0}); }
TEST(Halo, PeriodicBarWithAHaloWiderThanASlab) { check_halo({14, true, 5.0}); }

}  // namespace
}  // namespace granwave
