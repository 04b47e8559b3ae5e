// The rules of the [walls.<name>] tables and of the wall_cosine source: one bad input per
// case, reported against its key and line (walls_rules.cpp).
#include <gtest/gtest.h>

#include <ostream>

#include "config/temp_input.hpp"
#include "granwave/config/input.hpp"

namespace granwave {
namespace {

using test_support::Contains;
using test_support::load_error;
using test_support::StartsWith;
using test_support::TempDir;

struct WallCase {
  const char* name;
  const char* toml;
  const char* key;
  int line;
  const char* message;
};

void PrintTo(const WallCase& c, std::ostream* os) { *os << c.name; }

class WallRules : public ::testing::TestWithParam<WallCase> {};

TEST_P(WallRules, AreReportedAgainstTheKey) {
  const TempDir dir;
  const WallCase& c = GetParam();
  const InputError error = load_error(dir.write("in.toml", c.toml));
  EXPECT_EQ(error.key(), c.key);
  EXPECT_EQ(error.line(), c.line);
  EXPECT_TRUE(Contains(error.what(), c.message));
  EXPECT_TRUE(StartsWith(error.what(),
                         error.file() + ":" + std::to_string(c.line) + ": key '" + c.key + "': "));
}

// A pressure wall that every rule but the one under test accepts: "P" + the bad line.
#define PRESSURE_WALL "[walls.z_upper]\ncontrol = \"pressure\"\npressure = 5.0\nmass = 1e-6\n"

INSTANTIATE_TEST_SUITE_P(
    Walls, WallRules,
    ::testing::Values(
        WallCase{"unknown control", "[walls.z_upper]\ncontrol = \"moving\"\n",
                 "walls.z_upper.control", 2, "must be one of \"fixed\", \"pressure\""},
        WallCase{"pressure on a fixed wall", "[walls.z_upper]\npressure = 5.0\n",
                 "walls.z_upper.pressure", 2,
                 "a pressure target on a wall that does not move under pressure"},
        WallCase{"pressure on a cosine_step wall",
                 "[walls.z_upper]\ncontrol = \"cosine_step\"\namplitude = 1e-8\nperiod = "
                 "1e-5\npressure = 5.0\n",
                 "walls.z_upper.pressure", 5, "set control = \"pressure\" or remove it"},
        WallCase{"pressure control without pressure",
                 "[walls.z_upper]\ncontrol = \"pressure\"\nmass = 1e-6\n", "walls.z_upper.pressure",
                 2, "is required for walls.z_upper.control"},
        WallCase{"pressure not positive",
                 "[walls.z_upper]\ncontrol = \"pressure\"\npressure = 0.0\nmass = 1e-6\n",
                 "walls.z_upper.pressure", 3, "must be > 0 for walls.z_upper.control"},
        WallCase{"pressure control without mass",
                 "[walls.z_upper]\ncontrol = \"pressure\"\npressure = 5.0\n", "walls.z_upper.mass",
                 2, "is required for walls.z_upper.control"},
        WallCase{"pressure wall of zero mass",
                 "[walls.z_upper]\ncontrol = \"pressure\"\npressure = 5.0\nmass = 0\n",
                 "walls.z_upper.mass", 4, "must be > 0"},
        WallCase{"negative final pressure", PRESSURE_WALL "pressure_final = -1.0\n",
                 "walls.z_upper.pressure_final", 5, "must be >= 0"},
        WallCase{"final pressure without ramp time", PRESSURE_WALL "pressure_final = 1e-4\n",
                 "walls.z_upper.ramp_time", 5, "is required with walls.z_upper.pressure_final"},
        WallCase{"zero ramp time", PRESSURE_WALL "pressure_final = 1e-4\nramp_time = 0.0\n",
                 "walls.z_upper.ramp_time", 6, "must be > 0 with walls.z_upper.pressure_final"},
        WallCase{"ramp time without final pressure", PRESSURE_WALL "ramp_time = 1.0\n",
                 "walls.z_upper.ramp_time", 5, "is read only with walls.z_upper.pressure_final"},
        WallCase{"negative damping", PRESSURE_WALL "damping = -1.0\n", "walls.z_upper.damping", 5,
                 "must be >= 0"},
        WallCase{"negative start", PRESSURE_WALL "start = -1.0\n", "walls.z_upper.start", 5,
                 "must be >= 0"},
        WallCase{"mass on a fixed wall", "[walls.z_lower]\nmass = 1.0\n", "walls.z_lower.mass", 2,
                 "is read only with control = \"pressure\", not with walls.z_lower.control"},
        WallCase{"start on a fixed wall", "[walls.z_lower]\nstart = 1.0\n", "walls.z_lower.start",
                 2, "is read only with control = \"pressure\" or \"cosine_step\""},
        WallCase{"amplitude on a pressure wall", PRESSURE_WALL "amplitude = 1e-8\n",
                 "walls.z_upper.amplitude", 5, "is read only with control = \"cosine_step\""},
        WallCase{"cosine_step without amplitude",
                 "[walls.z_lower]\ncontrol = \"cosine_step\"\nperiod = 1e-5\n",
                 "walls.z_lower.amplitude", 2, "is required for walls.z_lower.control"},
        WallCase{"cosine_step of zero amplitude",
                 "[walls.z_lower]\ncontrol = \"cosine_step\"\namplitude = 0\nperiod = 1e-5\n",
                 "walls.z_lower.amplitude", 3, "must not be 0"},
        WallCase{"cosine_step without period",
                 "[walls.z_lower]\ncontrol = \"cosine_step\"\namplitude = -1e-8\n",
                 "walls.z_lower.period", 2, "is required for walls.z_lower.control"},
        WallCase{"cosine_step of zero period",
                 "[walls.z_lower]\ncontrol = \"cosine_step\"\namplitude = 1e-8\nperiod = 0\n",
                 "walls.z_lower.period", 4, "must be > 0"},
        WallCase{"infinite position", "[walls.z_upper]\nposition = inf\n", "walls.z_upper.position",
                 2, "must be a finite number"},
        WallCase{"negative wall kc", "[walls.x_lower]\nkc = -1.0\n", "walls.x_lower.kc", 2,
                 "must be >= 0"},
        WallCase{"negative wall kt", "[walls.z_lower]\nkt = -1.0\n", "walls.z_lower.kt", 2,
                 "must be >= 0"},
        WallCase{"negative wall mu", "[walls.z_lower]\nmu = -0.1\n", "walls.z_lower.mu", 2,
                 "must be >= 0"},
        WallCase{"wall on a periodic axis", "[packing]\nnx = 4\n[walls.x_lower]\n", "walls.x_lower",
                 3, "a wall bounds the packing along x, which packing.periodic makes periodic"},
        WallCase{"wall on a periodic axis listed by the input",
                 "[walls.z_upper]\n[packing]\nperiodic = [\"x\", \"y\", \"z\"]\n", "walls.z_upper",
                 1, "remove \"z\" from packing.periodic"}));

// A wall_cosine source on z_lower with its receiver z_upper, but for one line.
#define WALL_PULSE "[source]\ntype = \"wall_cosine\"\nperiod = 3e-7\n"

INSTANTIATE_TEST_SUITE_P(
    WallSource, WallRules,
    ::testing::Values(
        WallCase{"unknown source wall",
                 WALL_PULSE "wall = \"z_middle\"\nwall_amplitude = 1e-10\n[walls.z_lower]\n",
                 "source.wall", 4, "must be one of \"x_lower\", \"x_upper\""},
        WallCase{"source wall missing", WALL_PULSE "wall_amplitude = 1e-10\n[walls.z_upper]\n",
                 "source.wall", 2, "names the wall walls.z_lower, which the input does not have"},
        WallCase{"no receiver wall", WALL_PULSE "wall_amplitude = 1e-10\n[walls.z_lower]\n",
                 "source.wall", 2,
                 "a wall pulse needs a receiver wall: walls.z_upper, the wall opposite "
                 "walls.z_lower, is missing"},
        WallCase{"no receiver of an upper source wall",
                 WALL_PULSE "wall = \"z_upper\"\nwall_amplitude = 1e-10\n[walls.z_upper]\n",
                 "source.wall", 4, "walls.z_lower, the wall opposite walls.z_upper, is missing"},
        WallCase{"source wall under pressure control",
                 WALL_PULSE "wall = \"z_upper\"\nwall_amplitude = 1e-10\n[walls.z_lower]\n"
                            "[walls.z_upper]\ncontrol = \"pressure\"\npressure = 1.0\nmass = 1.0\n",
                 "source.wall", 4, "whose control is \"pressure\""},
        WallCase{"no wall amplitude", WALL_PULSE "[walls.z_lower]\n[walls.z_upper]\n",
                 "source.wall_amplitude", 2, "is required for source.type = \"wall_cosine\""},
        WallCase{"zero wall amplitude",
                 WALL_PULSE "wall_amplitude = 0.0\n[walls.z_lower]\n[walls.z_upper]\n",
                 "source.wall_amplitude", 4, "must not be 0 for source.type = \"wall_cosine\""},
        WallCase{"no period", "[source]\ntype = \"wall_cosine\"\nwall_amplitude = 1e-10\n",
                 "source.period", 2, "is required for source.type = \"wall_cosine\""}));

TEST(WallSource, APulseBetweenTwoFixedWallsIsAccepted) {
  const TempDir dir;
  const Input in =
      load_input(dir.write("in.toml", WALL_PULSE
                           "wall = \"x_upper\"\nwall_amplitude = -1e-10\n[walls.x_lower]\n"
                           "[walls.x_upper]\n[packing]\nperiodic = [\"y\"]\n"));
  EXPECT_EQ(in.source.wall, "x_upper");
  EXPECT_TRUE(in.walls.wall[0].enabled);
  EXPECT_TRUE(in.walls.wall[1].enabled);
}

TEST(WallSource, AMissingWallAskedForByASetNamesThatSet) {
  const TempDir dir;
  const InputError error =
      load_error(dir.write("in.toml", "[walls.z_lower]\n"),
                 {"source.type=wall_cosine", "source.period=1e-5", "source.wall_amplitude=1e-8"});
  EXPECT_EQ(error.key(), "source.wall");
  EXPECT_EQ(error.line(), 0);
  EXPECT_TRUE(Contains(error.what(), "a wall pulse needs a receiver wall"));
  EXPECT_TRUE(Contains(error.what(), "(from --set source.type=wall_cosine)"));
}

TEST(WallSource, ItsKeysAreIgnoredByOtherSources) {
  const TempDir dir;
  const Input in = load_input(dir.write("in.toml", "[source]\nwall = \"z_upper\"\n"));
  EXPECT_EQ(in.source.type, "velocity_pulse");
  EXPECT_EQ(in.toml_text.find("wall"), std::string::npos);
}

TEST(WallRules, APackingFileBringsItsOwnPeriodicAxes) {
  // packing.periodic is not the box of a packing file: the engine checks walls against it.
  const TempDir dir;
  const std::string packing = dir.write("packing.h5", "not looked at here");
  const Input in = load_input(dir.write(
      "in.toml", "[packing]\ntype = \"file\"\npath = \"" + packing + "\"\n[walls.x_lower]\n"));
  EXPECT_TRUE(in.walls.wall[0].enabled);
}

}  // namespace
}  // namespace granwave
