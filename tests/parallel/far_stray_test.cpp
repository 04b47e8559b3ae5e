// Particles that stray beyond a ring neighbour's slab between two neighbour-list rebuilds:
// the migration then goes through the general exchange (all ranks, decided by one
// reduction), counted in the communicator's ExchangeCounts, and nothing else changes. A
// periodic ring of P slabs has ranks beyond the two neighbours only for P >= 4, so the
// general path is asserted there and its absence below. Run by ctest at 1, 2, 3 and 4
// ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

#include "granwave/config/input.hpp"
#include "granwave/packing/fcc_bar.hpp"
#include "granwave/parallel/mpi_communicator.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {
namespace {

int world_size() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

TEST(FarStray, JumpAcrossHalfTheBarCarriesItsContactEntries) {
  MpiCommunicator comm(MPI_COMM_WORLD);
  FccBarSpec spec;
  spec.nx = spec.ny = 2;
  spec.layers = 18;
  spec.periodic[2] = true;
  Packing mine = build_fcc_bar(spec);
  comm.distribute(mine.particles, nullptr, mine.box, mine.layer_z,
                  count_per_layer(mine.particles.layer, mine.n_layers), 2.2 * spec.radius);
  ParticleStore& p = mine.particles;
  // Particle 0 (layer 0) jumps half the bar; it owns two contact entries with history.
  constexpr GlobalId kJumper = 0;
  const double half = 0.5 * mine.box.length(2);
  ContactList contacts(2);
  std::vector<GlobalId> owners(p.id.begin(), p.id.begin() + p.n_local());
  contacts.reset(owners);
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    if (p.id[i] == kJumper) {
      p.r[2][i] += half;
      const double history_a[2] = {1.25, -3.5}, history_b[2] = {0.0, 7.0};
      contacts.add_saved_partner(1, {0.0, 0.0, 0.5}, 1, history_a);
      contacts.add_saved_partner(4, {0.0, 0.0, 0.0}, 0, history_b);
    }
    contacts.close_owner();
  }
  const SlabDecomposition& slabs = *comm.decomposition();
  const int new_owner = slabs.rank_of_z(mine.box.wrap(2, mine.layer_z[0] + half));
  comm.migrate_and_rebuild_halo(p, contacts);

  const ExchangeCounts& counts = comm.exchange_counts();
  EXPECT_EQ(counts.rebuilds, 1);
  EXPECT_EQ(counts.general_migrations, world_size() >= 4 ? 1 : 0);
  EXPECT_EQ(counts.general_halos, 0);
  EXPECT_GT(counts.rebuild.messages, 0);  // the ring messages of the halo, at least
  bool owned_here = false;
  for (std::size_t i = 0; i < p.n_local(); ++i) owned_here |= p.id[i] == kJumper;
  EXPECT_EQ(owned_here, comm.rank() == new_owner) << "rank " << comm.rank();
  if (comm.rank() == new_owner) {
    std::size_t o = 0;
    while (o < contacts.n_owners() && contacts.owner_id[o] != kJumper) ++o;
    ASSERT_LT(o, contacts.n_owners());
    ASSERT_EQ(contacts.end(o) - contacts.begin(o), 2u);
    const std::size_t k = contacts.begin(o);
    EXPECT_EQ(contacts.partner_id[k], 1);
    EXPECT_EQ(contacts.touching[k], 1);
    EXPECT_EQ(contacts.shift(k).z, 0.5);
    EXPECT_EQ(contacts.history[2 * k], 1.25);
    EXPECT_EQ(contacts.history[2 * k + 1], -3.5);
    EXPECT_EQ(contacts.partner_id[k + 1], 4);
    EXPECT_EQ(contacts.history[2 * k + 3], 7.0);
  }
  long long owned = static_cast<long long>(p.n_local());
  MPI_Allreduce(MPI_IN_PLACE, &owned, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(owned, 4LL * spec.layers);
}

struct GasTrace {
  std::vector<std::vector<double>> layers, globals;
  ExchangeCounts counts;
};

// A loose gas of 8 layers whose layer 3 flies along z at 3e4 m/s: 7.5 mm a step, more than
// a slab of two layers (6.2 mm) at 4 ranks, so that about one step in five it lands two
// slabs on. Its rows are then far from their home slab too. The flight is unphysical (the
// monitor of `granwave run` would stop it) but deterministic.
GasTrace fly(Communicator& comm) {
  const Input input = load_input(std::string(GRANWAVE_SOURCE_DIR) + "/inputs/random_loose_gas.toml",
                                 {"packing.layers=8", "output.progress=false"});
  Simulation sim(input, comm);
  sim.prepare();
  ParticleStore& p = sim.particles();
  for (std::size_t i = 0; i < p.n_local(); ++i)
    if (p.layer[i] == 3) p.v[2][i] += 3.0e4;
  GasTrace t;
  const ExchangeCounts before = comm.exchange_counts();
  for (long s = 1; s <= 60; ++s) {
    sim.step(s % 4 == 0);
    if (s % 4 != 0) continue;
    const Sample& sample = sim.sample_on_root();
    t.layers.push_back(sample.layers);
    t.globals.push_back(sample.globals);
  }
  t.counts = comm.exchange_counts();
  t.counts.rebuilds -= before.rebuilds;
  t.counts.general_migrations -= before.general_migrations;
  t.counts.general_halos -= before.general_halos;
  t.counts.general_layer_reductions -= before.general_layer_reductions;
  return t;
}

TEST(FarStray, FlyingLayerOfAGasGivesTheSerialSignals) {
  MpiCommunicator world(MPI_COMM_WORLD);
  const GasTrace parallel = fly(world);
  const bool beyond_ring = world.size() >= 4;
  EXPECT_EQ(parallel.counts.rebuilds, 60);  // the flying layer moves past skin/2 each step
  EXPECT_EQ(parallel.counts.general_halos, 0);
  if (beyond_ring) {
    EXPECT_GT(parallel.counts.general_migrations, 3);   // about one step in five
    EXPECT_LT(parallel.counts.general_migrations, 60);  // some steps land next door only
    EXPECT_GT(parallel.counts.general_layer_reductions, 0);
  } else {
    EXPECT_EQ(parallel.counts.general_migrations, 0);
    EXPECT_EQ(parallel.counts.general_layer_reductions, 0);
  }
  if (world.rank() != 0) return;
  SerialCommunicator serial;
  const GasTrace reference = fly(serial);
  ASSERT_EQ(parallel.layers.size(), reference.layers.size());
  for (std::size_t k = 0; k < reference.layers.size(); ++k) {
    ASSERT_EQ(parallel.layers[k], reference.layers[k]) << "layer signals of sample " << k;
    ASSERT_EQ(parallel.globals[k], reference.globals[k]) << "globals of sample " << k;
  }
  // The flight really crossed the bar: layer 3's mean u_z is more than the bar's length.
  const double bar = 8 * 3.1e-3;
  const std::size_t u_z_of_layer_3 = 2 * 8 + 3;  // fields u_x, u_y, u_z, each [8 layers]
  EXPECT_GT(std::abs(reference.layers.back()[u_z_of_layer_3]), bar);
}

}  // namespace
}  // namespace granwave
