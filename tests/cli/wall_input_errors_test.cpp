// Issue 17's bad inputs about walls and units, seen from outside: `granwave run` exits with
// status 2 and one line naming the file, the line and the key, and writes no complete run
// file. Walls that overlap particles at the start are the engine's to refuse (they need the
// built packing) and are tested with it.
#include <gtest/gtest.h>

#include <string>

#include "cli/cli_support.hpp"

namespace granwave::cli_test {
namespace {

// Runs `text`; the error must point at `key` on the line `key_line`.
void expect_refused(const std::string& text, const std::string& key, const std::string& key_line,
                    const std::string& problem) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", text);
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out});
  EXPECT_INPUT_ERROR(o, dir, out, input, line_number(text, key_line), key);
  EXPECT_TRUE(Contains(o.err, problem)) << o;
}

// Acceptance 5, "a pressure target with no movable wall": a pressure on a fixed wall...
TEST(CliWallInputErrors, PressureTargetOnAFixedWall) {
  expect_refused(reference_input() + "\n[walls.z_upper]\npressure = 1.0e5\n",
                 "walls.z_upper.pressure", "pressure = 1.0e5",
                 "a pressure target on a wall that does not move under pressure");
}

// ... and a pressure-controlled wall without its target.
TEST(CliWallInputErrors, PressureControlWithoutAPressure) {
  expect_refused(reference_input() + "\n[walls.z_upper]\ncontrol = \"pressure\"\nmass = 1.0e-3\n",
                 "walls.z_upper.pressure", "control = \"pressure\"",
                 "is required for walls.z_upper.control = \"pressure\"");
}

// Acceptance 5, "a wall pulse with no receiver wall".
TEST(CliWallInputErrors, WallPulseWithoutAReceiverWall) {
  expect_refused(with_line(reference_input(), "type = \"velocity_pulse\"",
                           "type = \"wall_cosine\"\nperiod = 1.0e-5\nwall = \"z_lower\"\n"
                           "wall_amplitude = 1.0e-8") +
                     "\n[walls.z_lower]\n",
                 "source.wall", "wall = \"z_lower\"",
                 "a wall pulse needs a receiver wall: walls.z_upper");
}

TEST(CliWallInputErrors, WallPulseWithoutItsWall) {
  expect_refused(with_line(reference_input(), "type = \"velocity_pulse\"",
                           "type = \"wall_cosine\"\nperiod = 1.0e-5\nwall_amplitude = 1.0e-8"),
                 "source.wall", "type = \"wall_cosine\"",
                 "names the wall walls.z_lower, which the input does not have");
}

// Acceptance 5, "reduced units mixed with SI keys": the reference input's SI density in an
// input that declares reduced units.
TEST(CliWallInputErrors, ReducedUnitsMixedWithAnSIValue) {
  expect_refused(reference_input() + "\n[units]\nsystem = \"reduced\"\n", "particles.density",
                 "density = 2000.0", "it looks like an SI value in an input in reduced units");
}

TEST(CliWallInputErrors, UnitSizesInAnSIInput) {
  expect_refused(reference_input() + "\n[units]\nlength = 1.0e-3\n", "units.length",
                 "length = 1.0e-3", "is read only with units.system = \"reduced\"");
}

TEST(CliWallInputErrors, WallOnAPeriodicAxis) {
  expect_refused(reference_input() + "\n[walls.x_lower]\nmu = 0.0\n", "walls.x_lower",
                 "[walls.x_lower]", "which packing.periodic makes periodic");
}

// From --set, the message names the option instead of a line.
TEST(CliWallInputErrors, PressureTargetFromSet) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  const std::string out = dir.path("out.h5");
  const Outcome o =
      run_granwave(dir, {"run", input, "--set", "walls.z_upper.pressure=1e5", "--out", out});
  EXPECT_INPUT_ERROR(o, dir, out, input, 0, "walls.z_upper.pressure");
  EXPECT_TRUE(Contains(o.err, "(from --set walls.z_upper.pressure=1e5)")) << o;
}

}  // namespace
}  // namespace granwave::cli_test
