// What a refused --resume names: the keys of the trajectory that differ, with both values.
#include <gtest/gtest.h>

#include "granwave/config/input.hpp"

namespace granwave {
namespace {

TEST(TrajectoryDifferences, NamesEachDifferingKeyWithBothValues) {
  const std::string stored =
      "[contact]\nkn = 1e5\nkt = 0.0\n[packing]\nlayers = 200\n[run]\nduration = 1e-3\n";
  const std::string now =
      "[contact]\nkn = 2e5\nkt = 0.0\n[packing]\nlayers = 200\nnx = 5\n[run]\nduration = 2e-3\n";
  const std::vector<std::string> d = trajectory_differences(stored, now);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0], "contact.kn = 1e+05 in the file, 2e+05 now");
  EXPECT_EQ(d[1], "packing.nx = (not set) in the file, 5 now");
}

TEST(TrajectoryDifferences, NoneWhereOnlyDurationAndOutputDiffer) {
  const std::string a = "[run]\nduration = 1e-3\n[output]\nfile = \"a.h5\"\ninterval = 1e-6\n";
  const std::string b = "[run]\nduration = 3e-3\n[output]\nfile = \"b.h5\"\ninterval = 1e-6\n";
  EXPECT_TRUE(trajectory_differences(a, b).empty());
  const std::vector<std::string> d =
      trajectory_differences(a, "[run]\nduration = 3e-3\n[output]\ninterval = 2e-6\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].rfind("output.interval = ", 0), 0u) << d[0];
}

TEST(TrajectoryDifferences, StringsAndArraysAreShownAsTOML) {
  const std::vector<std::string> d =
      trajectory_differences("[source]\ntype = \"velocity_pulse\"\nvelocity = [0.0, 0.0, 0.01]\n",
                             "[source]\ntype = \"layer_shift\"\nvelocity = [0.0, 0.0, 0.02]\n");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0], "source.type = 'velocity_pulse' in the file, 'layer_shift' now");
  EXPECT_EQ(d[1], "source.velocity = [ 0.0, 0.0, 0.01 ] in the file, [ 0.0, 0.0, 0.02 ] now");
}

}  // namespace
}  // namespace granwave
