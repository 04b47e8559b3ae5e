// Saved states read by slab (granwave/simulation/slab_reading.hpp): every rank reads only
// the rows its slab owns, the shares together are the whole state, and damage anywhere is
// refused on every rank with the same message naming the dataset and the file's row. The
// file's ids are not in layer order, so a slab's rows are scattered through the file.
// Run by ctest at 1, 2, 3 and 4 ranks.
#include "granwave/simulation/slab_reading.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numeric>
#include <string>
#include <vector>

#include "granwave/domain/slab_decomposition.hpp"
#include "granwave/io/file_error.hpp"
#include "granwave/io/packing_file.hpp"
#include "granwave/parallel/mpi_communicator.hpp"

namespace granwave {
namespace {

constexpr int kLayers = 11, kPerLayer = 3;
constexpr double kSpacing = 1.0e-3;

// Particle k of layer l has id l + kLayers k: rows in id order cycle through the layers.
// Each particle owns an entry with the next one of its layer and one with the particle
// of the next layer at the same place.
PackingFileRecord scattered_packing() {
  PackingFileRecord p;
  p.granwave_version = "test";
  p.n_layers = kLayers;
  p.layer_spacing = kSpacing;
  p.box_lo = {0.0, 0.0, -0.5 * kSpacing};
  p.box_hi = {kPerLayer * kSpacing, kSpacing, (kLayers - 0.5) * kSpacing};
  for (int l = 0; l < kLayers; ++l) p.layer_z.push_back(l * kSpacing);
  CheckpointRecord& s = p.state;
  s.history_size = 2;
  for (int k = 0; k < kPerLayer; ++k)
    for (int l = 0; l < kLayers; ++l) {
      const std::int64_t id = l + kLayers * k;
      s.id.push_back(id);
      s.layer.push_back(l);
      s.fixed.push_back(0);
      for (auto* column : {&s.radius, &s.mass, &s.inertia, &s.inv_mass, &s.inv_inertia})
        column->push_back(1.0 + 0.001 * double(id));
      const double place[3] = {(k + 0.5) * kSpacing, 0.5 * kSpacing, l * kSpacing + 1e-6 * k};
      for (auto* column : {&s.position, &s.position0})
        column->insert(column->end(), place, place + 3);
      for (auto* column : {&s.velocity, &s.angular_velocity, &s.force, &s.torque, &s.rotation})
        column->insert(column->end(), {0.1 * double(id), 0.0, -0.2});
      for (const std::int64_t partner : {(id + kLayers) % (kLayers * kPerLayer), id + 1}) {
        if (partner % kLayers == 0 && partner == id + 1) continue;  // no next layer at the top
        s.owner_id.push_back(id);
        s.partner_id.push_back(partner);
        s.shift.insert(s.shift.end(), {0.0, 0.0, 0.0});
        s.touching.push_back(1);
        s.history.insert(s.history.end(), {double(id), double(partner)});
      }
    }
  return p;
}

Packing frame_of(const PackingFileRecord& p) {
  Packing packing;
  packing.box.lo = {p.box_lo[0], p.box_lo[1], p.box_lo[2]};
  packing.box.hi = {p.box_hi[0], p.box_hi[1], p.box_hi[2]};
  packing.n_layers = p.n_layers;
  packing.layer_spacing = p.layer_spacing;
  packing.layer_z = p.layer_z;
  return packing;
}

// Rank 0 writes `record` (changed by `damage`) to a file every rank then reads.
std::string shared_file(MpiCommunicator& comm, const std::string& name,
                        const std::function<void(PackingFileRecord&)>& damage = {}) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("granwave_slab_" + name + ".h5")).string();
  if (comm.rank() == 0) {
    PackingFileRecord record = scattered_packing();
    if (damage) damage(record);
    write_packing_file(path, record);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return path;
}

TEST(SlabReading, EachRankReadsTheRowsItsSlabOwnsAndTogetherTheWholeState) {
  MpiCommunicator comm(MPI_COMM_WORLD);
  const PackingFileRecord whole = scattered_packing();
  const Packing packing = frame_of(whole);
  const std::string path = shared_file(comm, "whole");
  const StateShare share = read_slab(comm, path, "packing/state", packing);
  const CheckpointRecord& mine = share.state;

  EXPECT_EQ(share.particles, kLayers * kPerLayer);
  EXPECT_EQ(share.entries, static_cast<std::int64_t>(whole.state.owner_id.size()));
  EXPECT_EQ(share.particles_per_layer, std::vector<std::int64_t>(kLayers, kPerLayer));
  const SlabDecomposition slabs(share.particles_per_layer, packing.layer_z, packing.box.lo.z,
                                packing.box.hi.z, comm.size());
  for (std::size_t i = 0; i < mine.id.size(); ++i)
    EXPECT_EQ(slabs.rank_of_z(mine.position[3 * i + 2]), comm.rank()) << "id " << mine.id[i];
  // Every entry read is owned by a particle read here, in the file's order.
  for (std::int64_t owner : mine.owner_id)
    EXPECT_TRUE(std::binary_search(mine.id.begin(), mine.id.end(), owner)) << owner;
  EXPECT_TRUE(std::is_sorted(mine.owner_id.begin(), mine.owner_id.end()));
  // The values came along with their rows.
  for (std::size_t i = 0; i < mine.id.size(); ++i) {
    EXPECT_EQ(mine.velocity[3 * i], 0.1 * double(mine.id[i]));
    EXPECT_EQ(mine.layer[i], mine.id[i] % kLayers);
  }
  for (std::size_t k = 0; k < mine.owner_id.size(); ++k)
    EXPECT_EQ(mine.history[2 * k + 1], double(mine.partner_id[k]));

  // Over all ranks: each particle and each entry exactly once.
  std::vector<std::int64_t> ids = comm.gather_to_root(mine.id);
  std::vector<std::int64_t> owners = comm.gather_to_root(mine.owner_id);
  if (comm.rank() == 0) {
    std::sort(ids.begin(), ids.end());
    std::vector<std::int64_t> expected(kLayers * kPerLayer);
    std::iota(expected.begin(), expected.end(), 0);
    EXPECT_EQ(ids, expected);
    std::sort(owners.begin(), owners.end());
    EXPECT_EQ(owners, whole.state.owner_id);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (comm.rank() == 0) std::filesystem::remove(path);
}

// The refusal every rank throws for the file `damage` makes.
std::string refusal(MpiCommunicator& comm, const std::string& name,
                    const std::function<void(PackingFileRecord&)>& damage) {
  const std::string path = shared_file(comm, name, damage);
  std::string message;
  try {
    read_slab(comm, path, "packing/state", frame_of(scattered_packing()));
  } catch (const FileError& e) {
    message = e.what();
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (comm.rank() == 0) std::filesystem::remove(path);
  return message;
}

TEST(SlabReading, DamageInOneRanksRowsIsRefusedOnEveryRankNamingTheFileRow) {
  MpiCommunicator comm(MPI_COMM_WORLD);
  // Row 21 is id 21, in the top layer (10): the last rank's.
  const std::string velocity =
      refusal(comm, "velocity", [](PackingFileRecord& p) { p.state.velocity[3 * 21 + 1] = NAN; });
  EXPECT_NE(velocity.find("/packing/state/velocity: row 21 holds nan"), std::string::npos)
      << velocity;
  const std::string partner = refusal(comm, "partner", [](PackingFileRecord& p) {
    p.state.partner_id.back() = 999;  // an entry of the last particle (id 32, layer 10)
  });
  EXPECT_NE(partner.find("/packing/state/partner_id: row " +
                         std::to_string(scattered_packing().state.partner_id.size() - 1) +
                         " names particle id 999"),
            std::string::npos)
      << partner;
  const std::string layer =
      refusal(comm, "layer", [](PackingFileRecord& p) { p.state.layer[4] = kLayers; });
  EXPECT_NE(layer.find("/packing/state/layer: row 4 holds layer 11"), std::string::npos) << layer;
  const std::string order =
      refusal(comm, "order", [](PackingFileRecord& p) { std::swap(p.state.id[5], p.state.id[6]); });
  EXPECT_NE(order.find("/packing/state/id: row 6 holds id 5 after id 6"), std::string::npos)
      << order;
}

}  // namespace
}  // namespace granwave
