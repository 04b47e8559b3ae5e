// Reading the [walls.<name>] tables and the wall_cosine source's keys, and how they are
// recorded in the effective input and its trajectory part.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "config/temp_input.hpp"
#include "granwave/config/input.hpp"

namespace granwave {
namespace {

using test_support::Contains;
using test_support::TempDir;

constexpr std::size_t kZLower = 4, kZUpper = 5;

// Two z walls (z is not periodic by default): a fixed source wall and a pressure wall.
constexpr const char* kTwoWalls = R"([walls.z_lower]
kc = 2000.0
mu = 0.0

[walls.z_upper]
control = "pressure"
position = 0.25
pressure = 1.0e6
pressure_final = 10.0
ramp_time = 1.25e-3
mass = 1e-9
damping = 1e-5
start = 1e-4
kt = 100.0
mu = 0.5

[source]
type = "wall_cosine"
wall = "z_lower"
wall_amplitude = 1e-10
period = 3e-7
)";

TEST(WallsInput, AbsentTablesLeaveEveryWallOut) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", ""));
  EXPECT_FALSE(in.walls.any());
  for (const WallInput& w : in.walls.wall) EXPECT_FALSE(w.enabled);
}

TEST(WallsInput, AnEmptyTablePutsAFixedWallIn) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", "[walls.z_upper]\n"));
  EXPECT_TRUE(in.walls.any());
  const WallInput& w = in.walls.wall[kZUpper];
  EXPECT_TRUE(w.enabled);
  EXPECT_EQ(w.control, "fixed");
  EXPECT_FALSE(w.position.has_value());
  EXPECT_FALSE(w.kc.has_value());
  EXPECT_EQ(w.kt, 0.0);
  EXPECT_FALSE(in.walls.wall[kZLower].enabled);
}

TEST(WallsInput, EveryKeyIsRead) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", kTwoWalls));
  const WallInput& lower = in.walls.wall[kZLower];
  EXPECT_TRUE(lower.enabled);
  ASSERT_TRUE(lower.kc.has_value());
  EXPECT_EQ(*lower.kc, 2000.0);
  const WallInput& upper = in.walls.wall[kZUpper];
  EXPECT_EQ(upper.control, "pressure");
  ASSERT_TRUE(upper.position.has_value());
  EXPECT_EQ(*upper.position, 0.25);
  EXPECT_EQ(upper.pressure, 1.0e6);
  ASSERT_TRUE(upper.pressure_final.has_value());
  EXPECT_EQ(*upper.pressure_final, 10.0);
  EXPECT_EQ(upper.ramp_time, 1.25e-3);
  EXPECT_EQ(upper.mass, 1e-9);
  EXPECT_EQ(upper.damping, 1e-5);
  EXPECT_EQ(upper.start, 1e-4);
  EXPECT_EQ(upper.kt, 100.0);
  EXPECT_EQ(upper.mu, 0.5);
  EXPECT_EQ(in.source.type, "wall_cosine");
  EXPECT_EQ(in.source.wall, "z_lower");
  EXPECT_EQ(in.source.wall_amplitude, 1e-10);
  EXPECT_EQ(in.source.period, 3e-7);
}

TEST(WallsInput, CosineStepWall) {
  const TempDir dir;
  const Input in = load_input(dir.write(
      "in.toml",
      "[walls.x_upper]\ncontrol = \"cosine_step\"\namplitude = 2e-8\nperiod = 5e-5\nstart = "
      "1e-5\n[packing]\nperiodic = [\"y\"]\n"));
  const WallInput& w = in.walls.wall[1];
  EXPECT_EQ(w.control, "cosine_step");
  EXPECT_EQ(w.amplitude, 2e-8);
  EXPECT_EQ(w.period, 5e-5);
  EXPECT_EQ(w.start, 1e-5);
}

TEST(WallsInput, AMisspeltWallOrKeyIsUnknown) {
  const TempDir dir;
  const InputError table = test_support::load_error(dir.write("a.toml", "[walls.z_uper]\n"));
  EXPECT_EQ(table.key(), "walls.z_uper");
  EXPECT_TRUE(Contains(table.what(), "unknown table; did you mean 'walls.z_upper'?"));
  const InputError key =
      test_support::load_error(dir.write("b.toml", "[walls.z_upper]\npresure = 1.0\n"));
  EXPECT_EQ(key.key(), "walls.z_upper.presure");
  EXPECT_EQ(key.line(), 2);
  EXPECT_TRUE(Contains(key.what(), "did you mean 'walls.z_upper.pressure'?"));
}

TEST(WallsInput, EngineErrorsAboutAWallPointAtItsTable) {
  // The engine's check of walls against the built packing names the wall's table.
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", kTwoWalls));
  const InputError error = in.error("walls.z_upper", "overlaps 3 particles at the start");
  EXPECT_EQ(error.line(), 5);
  EXPECT_TRUE(Contains(error.what(), ":5: key 'walls.z_upper': overlaps 3 particles"));
}

TEST(WallsInput, SetCanAddAWall) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", ""), {"walls.z_lower.mu=0.3"});
  EXPECT_TRUE(in.walls.wall[kZLower].enabled);
  EXPECT_EQ(in.walls.wall[kZLower].mu, 0.3);
}

TEST(WallsRecord, TheEffectiveInputHoldsThePresentWallsAndReadsBack) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", kTwoWalls));
  const toml::table stored = toml::parse(in.toml_text);
  EXPECT_EQ(stored["walls"]["z_lower"]["control"].value_or(std::string()), "fixed");
  EXPECT_EQ(stored["walls"]["z_lower"]["kc"].value_or(0.0), 2000.0);
  EXPECT_EQ(stored["walls"]["z_upper"]["pressure"].value_or(0.0), 1.0e6);
  EXPECT_EQ(stored["walls"]["z_upper"]["ramp_time"].value_or(0.0), 1.25e-3);
  EXPECT_EQ(stored["source"]["wall"].value_or(std::string()), "z_lower");
  EXPECT_EQ(stored["source"]["wall_amplitude"].value_or(0.0), 1e-10);
  // Keys a control does not read are left out (they would be refused on reading back).
  EXPECT_FALSE(stored["walls"]["z_lower"]["pressure"]);
  EXPECT_FALSE(stored["walls"]["z_lower"]["start"]);
  EXPECT_FALSE(stored["walls"]["z_upper"]["amplitude"]);
  EXPECT_FALSE(stored["walls"]["x_lower"]);

  const Input again = load_input(dir.write("again.toml", in.toml_text));
  EXPECT_EQ(again.toml_text, in.toml_text);
  EXPECT_EQ(*again.walls.wall[kZUpper].pressure_final, 10.0);
}

TEST(WallsRecord, InputsWithoutWallsReadAsBefore) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", ""));
  const toml::table stored = toml::parse(in.toml_text);
  EXPECT_FALSE(stored["walls"]);
  EXPECT_FALSE(stored["units"]);
  EXPECT_FALSE(stored["source"]["wall"]);
  EXPECT_FALSE(stored["source"]["wall_amplitude"]);
}

TEST(WallsRecord, WallsArePartOfTheTrajectory) {
  const TempDir dir;
  const Input a = load_input(dir.write("a.toml", kTwoWalls));
  const Input b = load_input(dir.write("b.toml", kTwoWalls), {"walls.z_upper.pressure=2e6"});
  EXPECT_TRUE(Contains(trajectory_toml(a.toml_text), "[walls.z_upper]"));
  const std::vector<std::string> d = trajectory_differences(a.toml_text, b.toml_text);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], "walls.z_upper.pressure = 1e+06 in the file, 2e+06 now");
  const Input c =
      load_input(dir.write("c.toml", kTwoWalls), {"walls.x_lower={}", "packing.periodic=[\"y\"]"});
  const std::vector<std::string> added = trajectory_differences(a.toml_text, c.toml_text);
  EXPECT_FALSE(added.empty());
  bool names_the_wall = false;
  for (const std::string& line : added)
    names_the_wall = names_the_wall || line.rfind("walls.x_lower.control = (not set)", 0) == 0;
  EXPECT_TRUE(names_the_wall);
}

}  // namespace
}  // namespace granwave
