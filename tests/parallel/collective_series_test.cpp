// The /signals series written collectively with parallel HDF5, every rank its own layers,
// read back on rank 0 as one process would have written them. Run at 1-4 ranks (one rank:
// the sec2 path).
#include <gtest/gtest.h>
#include <mpi.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "granwave/io/run_file.hpp"
#include "granwave/io/signal_series.hpp"
#include "granwave/parallel/mpi_communicator.hpp"
#include "granwave/parallel_io/collective_file_access.hpp"

namespace granwave {
namespace {

double layer_value(std::size_t t, std::size_t f, std::size_t l) {
  return 1.0e-3 * t + 10.0 * f + 0.01 * l + 1.0 / 3.0;
}
double global_value(std::size_t t, std::size_t g) { return -1.0 * t - 0.1 * g; }

TEST(CollectiveSeries, EveryRankWritesItsLayers) {
  MpiCommunicator world(MPI_COMM_WORLD);
  const int rank = world.rank(), size = world.size();
  // The same name on every rank: rank 0's pid, shared by a reduction.
  std::int64_t pid = rank == 0 ? getpid() : 0;
  world.sum_all(std::span<std::int64_t>(&pid, 1));
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("granwave_collective_" + std::to_string(pid) + ".h5"))
                               .string();
  constexpr std::size_t kLayers = 11;
  SignalLayout layout{{"a", "b", "c"}, {"g", "h"}, {}};
  for (std::size_t l = 0; l < kLayers; ++l) layout.layer_z.push_back(0.1 * l);
  if (rank == 0) RunFileWriter(path, {"test", "x = 1", size}, layout);  // 0 samples
  std::int64_t barrier = 0;
  world.sum_all(std::span<std::int64_t>(&barrier, 1));

  // Uneven ranges: rank r has layers [r * L / P, (r + 1) * L / P).
  const std::size_t lo = rank * kLayers / size, hi = (rank + 1) * kLayers / size;
  const std::unique_ptr<SharedFileAccess> access = collective_file_access(world);
  EXPECT_EQ(access != nullptr, size > 1);
  {
    SignalSeriesWriter series(path, 0, static_cast<int>(lo), static_cast<int>(hi - lo),
                              access.get());
    std::size_t t0 = 0;
    for (std::size_t count : {5u, 70u, 1u}) {
      std::vector<double> time, layers, globals;
      for (std::size_t t = t0; t < t0 + count; ++t) {
        time.push_back(0.5 * t);
        for (std::size_t f = 0; f < 3; ++f)
          for (std::size_t l = lo; l < hi; ++l) layers.push_back(layer_value(t, f, l));
        for (std::size_t g = 0; g < 2; ++g) globals.push_back(global_value(t, g));
      }
      series.append(static_cast<int>(count), time, layers, globals);
      t0 += count;
    }
    series.flush();
    series.close();
  }
  world.sum_all(std::span<std::int64_t>(&barrier, 1));
  int differing = 0;
  if (rank == 0) {
    RunFileWriter::reopen(path, 76, 0)->finish();
    const RunFileContents c = read_run_file(path);
    differing += !c.complete || c.time.size() != 76;
    for (std::size_t t = 0; t < c.time.size(); ++t) {
      differing += c.time[t] != 0.5 * t;
      for (std::size_t f = 0; f < 3; ++f)
        for (std::size_t l = 0; l < kLayers; ++l)
          differing += c.layer_data[f][t * kLayers + l] != layer_value(t, f, l);
      for (std::size_t g = 0; g < 2; ++g) differing += c.global_data[g][t] != global_value(t, g);
    }
    std::filesystem::remove(path);
    std::filesystem::remove(path + ".xdmf");
  }
  EXPECT_EQ(differing, 0);
}

}  // namespace
}  // namespace granwave
