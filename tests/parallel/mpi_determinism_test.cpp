// Bitwise determinism across decompositions: the same input run on the ranks of
// MPI_COMM_WORLD (split into z-slabs) and serially on rank 0 gives identical signals
// and final particle state. Run by ctest at 1, 2, 3 and 4 ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

#include "granwave/config/input.hpp"
#include "granwave/parallel/mpi_communicator.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {
namespace {

struct Trace {
  std::vector<std::vector<double>> layers, globals;  // per sample
  SnapshotRecord final_state;
};

// Runs `steps` steps, sampling every 5; `drift` is added to v_z of every mobile particle
// after the excitation, so that the whole bar travels through the slab boundaries.
Trace run(const Input& input, Communicator& comm, long steps, double drift) {
  Simulation sim(input, comm);
  sim.prepare();
  ParticleStore& p = sim.particles();
  for (std::size_t i = 0; i < p.n_local(); ++i)
    if (!p.fixed[i]) p.v[2][i] += drift;
  Trace t;
  auto keep = [&] {
    const Sample& s = sim.sample_on_root();  // all layers on rank 0, which compares
    t.layers.push_back(s.layers);
    t.globals.push_back(s.globals);
  };
  keep();
  for (long s = 1; s <= steps; ++s) {
    sim.step(s % 5 == 0);
    if (s % 5 == 0) keep();
  }
  t.final_state = sim.snapshot();
  return t;
}

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

void check_against_serial(const std::string& input_name, std::vector<std::string> overrides,
                          long steps, double drift) {
  overrides.push_back("output.progress=false");
  const Input input =
      load_input(std::string(GRANWAVE_SOURCE_DIR) + "/inputs/" + input_name, overrides);
  MpiCommunicator world(MPI_COMM_WORLD);
  const Trace parallel = run(input, world, steps, drift);
  if (world_rank() != 0) return;
  SerialCommunicator serial;
  const Trace reference = run(input, serial, steps, drift);
  ASSERT_EQ(parallel.layers.size(), reference.layers.size());
  for (std::size_t k = 0; k < reference.layers.size(); ++k) {
    ASSERT_EQ(parallel.layers[k], reference.layers[k]) << "layer signals of sample " << k;
    ASSERT_EQ(parallel.globals[k], reference.globals[k]) << "globals of sample " << k;
  }
  if (drift > 0.0) {
    // The drift really carried the particles past slab boundaries (u_z of layer 0).
    const double travelled = reference.layers.back()[2 * reference.layers.back().size() / 17];
    EXPECT_GT(travelled, 2.5e-3);
  }
  const SnapshotRecord &a = parallel.final_state, &b = reference.final_state;
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.angular_velocity, b.angular_velocity);
  EXPECT_EQ(a.force, b.force);
}

TEST(MpiDeterminism, FrictionlessPWave) {
  check_against_serial("fcc_p_wave.toml", {"packing.layers=48"}, 600, 0.0);
}

TEST(MpiDeterminism, FrictionalSWave) {
  check_against_serial("fcc_s_wave_kt02.toml", {"packing.layers=48"}, 600, 0.0);
}

TEST(MpiDeterminism, FrictionalSWaveAlongCrystalX) {
  // The turned crystal (packing.orientation = "x"): contacts reach two layers, s/2 apart.
  check_against_serial("fcc_s_wave_along_x.toml", {"packing.layers=48", "contact.kt=2e4"}, 600,
                       0.0);
}

TEST(MpiDeterminism, BarDriftingThroughSlabBoundaries) {
  // Periodic z, frictional, a sheared and spinning pulse, and a drift of 20 m/s: every
  // particle crosses several slab boundaries (4 um per step, layers 1.4 mm apart) and
  // the periodic seam, with its tangential springs.
  check_against_serial(
      "fcc_s_wave_kt02.toml",
      {"packing.layers=48", "packing.periodic=[\"x\",\"y\",\"z\"]", "packing.fixed_layers=[]",
       "source.angular_velocity=[0.0,0.0,30.0]", "neighbor.skin=2e-4"},
      1000, 20.0);
}

}  // namespace
}  // namespace granwave

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  // Only rank 0 reports; the other ranks take part in the runs.
  if (granwave::world_rank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int failed = RUN_ALL_TESTS();
  int any = failed;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return any;
}
