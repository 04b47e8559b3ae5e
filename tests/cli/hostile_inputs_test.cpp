// Inputs a careless or unlucky user gives (issue 15, case 8): each is refused with exit 2
// naming the key or the file, before anything is allocated or written, and never hangs.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace granwave::cli_test {
namespace {

Outcome run_with(const TempDir& dir, const std::string& input, std::vector<std::string> extra) {
  std::vector<std::string> args{"run", input, "--out", dir.path("out.h5")};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_granwave(dir, args);
}

TEST(HostileInputs, DeviceAsInputIsNotARegularFile) {
  const TempDir dir;
  const Outcome o = run_granwave(dir, {"run", "/dev/zero", "--out", dir.path("out.h5")});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "/dev/zero: cannot open input file: it is not a regular file")) << o;
  expect_no_complete_output(dir, dir.path("out.h5"));
}

TEST(HostileInputs, FifoAsInputDoesNotBlock) {
  const TempDir dir;
  const std::string fifo = dir.path("in.toml");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Nobody ever writes into the FIFO: opening it would block forever.
  const Outcome o = run_granwave(dir, {"run", fifo, "--out", dir.path("out.h5")});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "it is not a regular file")) << o;
}

TEST(HostileInputs, DurationOfAbsurdlyManySteps) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  const Outcome o = run_with(dir, input, {"--set", "run.duration=1e13"});
  EXPECT_INPUT_ERROR(o, dir, dir.path("out.h5"), input, 0, "run.duration");
  EXPECT_FALSE(Contains(o.err, "less than half a time step")) << o;
  EXPECT_TRUE(Contains(o.err, "steps")) << o;
}

TEST(HostileInputs, BarTooLargeForTheMachineIsRefusedBeforeAllocating) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  const Outcome layers = run_with(dir, input, {"--set", "packing.layers=1000000000"});
  EXPECT_INPUT_ERROR(layers, dir, dir.path("out.h5"), input, 0, "packing.layers");
  EXPECT_TRUE(Contains(layers.err, "more than the")) << layers;
  const Outcome wide =
      run_with(dir, input, {"--set", "packing.nx=100000", "--set", "packing.ny=100000"});
  EXPECT_INPUT_ERROR(wide, dir, dir.path("out.h5"), input, 0, "packing.nx");
}

TEST(HostileInputs, SourceOnAFixedLayer) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  for (const char* layer : {"source.layer=0", "source.layer=199"}) {
    const Outcome o = run_with(dir, input, {"--set", layer});
    EXPECT_INPUT_ERROR(o, dir, dir.path("out.h5"), input, 0, "source.layer");
    EXPECT_TRUE(Contains(o.err, "held fixed")) << o;
  }
}

TEST(HostileInputs, EmptyOutputName) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  for (const char* sub : {"run", "relax", "lattice"}) {
    const Outcome o = run_granwave(dir, {sub, input, "--out", ""});
    EXPECT_EQ(o.status, 2) << sub << "\n" << o;
    EXPECT_TRUE(Contains(o.err, "--out: needs a file name")) << o;
  }
}

}  // namespace
}  // namespace granwave::cli_test
