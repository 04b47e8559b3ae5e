// The timing breakdown over the ranks (/perf/timing): min, avg and max of values tagged by
// rank, and the rows of a real run's file consistent with each other. Run at 1-4 ranks.
#include <gtest/gtest.h>
#include <mpi.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "granwave/config/input.hpp"
#include "granwave/parallel/mpi_communicator.hpp"
#include "granwave/simulation/simulation.hpp"
#include "granwave/simulation/timing_breakdown.hpp"

namespace granwave {
namespace {

TEST(TimingBreakdown, MinAvgMaxOfValuesTaggedByRank) {
  MpiCommunicator world(MPI_COMM_WORLD);
  const double r = world.rank() + 1.0, p = world.size();
  const std::vector<PhaseTiming> rows =
      timing_breakdown(world, {r, 2.0 * r, 0.5, 0.25}, 10.0 * r, 3.0 * r);
  if (world.rank() != 0) {
    EXPECT_TRUE(rows.empty());
    return;
  }
  ASSERT_EQ(rows.size(), 7u);
  const char* names[] = {"force", "neighbor", "communication", "output", "other", "total", "relax"};
  // Each row's value on rank q (q + 1 = r): a r + b.
  const double a[] = {1.0, 2.0, 0.0, 0.0, 7.0, 10.0, 3.0};
  const double b[] = {0.0, 0.0, 0.5, 0.25, -0.75, 0.0, 0.0};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].phase, names[k]);
    EXPECT_DOUBLE_EQ(rows[k].min_seconds, a[k] + b[k]) << names[k];
    EXPECT_DOUBLE_EQ(rows[k].max_seconds, a[k] * p + b[k]) << names[k];
    EXPECT_DOUBLE_EQ(rows[k].avg_seconds, a[k] * (p + 1.0) / 2.0 + b[k]) << names[k];
    EXPECT_DOUBLE_EQ(rows[k].percent, 100.0 * rows[k].avg_seconds / (5.0 * (p + 1.0)));
  }
}

TEST(TimingBreakdown, RunFileRowsAgreeWithEachOther) {
  MpiCommunicator world(MPI_COMM_WORLD);
  std::int64_t pid = world.rank() == 0 ? getpid() : 0;  // one name on every rank
  world.sum_all(std::span<std::int64_t>(&pid, 1));
  const std::string path =
      (std::filesystem::temp_directory_path() / ("granwave_timing_" + std::to_string(pid) + ".h5"))
          .string();
  const Input input = load_input(std::string(GRANWAVE_SOURCE_DIR) + "/inputs/fcc_p_wave.toml",
                                 {"packing.layers=30", "run.duration=4e-5", "output.progress=false",
                                  "output.file=" + toml_string(path)});
  Simulation simulation(input, world);
  simulation.run(path, {});
  if (world.rank() != 0) return;
  const RunFileContents file = read_run_file(path);
  std::filesystem::remove(path);
  const std::vector<PhaseTiming>& rows = file.perf.timing;
  ASSERT_EQ(rows.size(), 6u);  // no relaxation in this run
  EXPECT_EQ(rows, simulation.last_timing());
  double measured = 0.0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_LE(rows[k].min_seconds, rows[k].avg_seconds) << rows[k].phase;
    EXPECT_LE(rows[k].avg_seconds, rows[k].max_seconds) << rows[k].phase;
    EXPECT_GE(rows[k].min_seconds, 0.0) << rows[k].phase;
    if (k < kLoopPhaseCount) measured += rows[k].avg_seconds;
  }
  const PhaseTiming& total = rows[5];
  EXPECT_EQ(total.phase, "total");
  EXPECT_GT(rows[0].avg_seconds, 0.0);  // the force passes took some time
  EXPECT_LE(measured, total.avg_seconds * (1.0 + 1e-12));
  EXPECT_NEAR(measured + rows[4].avg_seconds, total.avg_seconds, 1e-9 * total.avg_seconds);
  EXPECT_DOUBLE_EQ(total.percent, 100.0);
  // The loop's total is the window of wall_seconds, measured on every rank alike.
  EXPECT_LE(total.min_seconds, file.perf.wall_seconds);
  EXPECT_GE(total.max_seconds, file.perf.wall_seconds);
}

}  // namespace
}  // namespace granwave
