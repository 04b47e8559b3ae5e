// Walls the engine refuses once it has built or read the packing (the input rules cannot
// see where the particles are, nor a packing file's box): a wall placed inside the packing,
// and a wall on an axis the packing file makes periodic. Both exit with status 2, name the
// file, the line and the wall's key, and leave no complete run file.
#include <gtest/gtest.h>

#include <string>

#include "cli/cli_support.hpp"

namespace granwave::cli_test {
namespace {

// The reference bar, 20 layers (a quick set-up), with `walls` appended.
std::string short_bar_with(const std::string& walls) {
  return with_line(reference_input(), "layers = 200", "layers = 20") + "\n" + walls;
}

// A wall standing at `position_line` inside the bar: refused at that line.
void expect_overlap_refused(const std::string& wall, const std::string& position_line) {
  const TempDir dir;
  const std::string text = short_bar_with("[walls." + wall + "]\n" + position_line + "\n");
  const std::string input = dir.write("in.toml", text);
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out});
  EXPECT_INPUT_ERROR(o, dir, out, input, line_number(text, position_line),
                     "walls." + wall + ".position");
  EXPECT_TRUE(Contains(o.err, "particles overlap the wall at start")) << o;
}

// Layer 0 of the bar sits at the bottom, some 28 mm below layer 19: 4 mm is inside.
TEST(CliWallStart, LowerWallInsideThePackingIsRefused) {
  expect_overlap_refused("z_lower", "position = 0.004");
}

TEST(CliWallStart, UpperWallInsideThePackingIsRefused) {
  expect_overlap_refused("z_upper", "position = 0.004");
}

// The same wall just below the packing is accepted: what is refused is the overlap, not
// the key.
TEST(CliWallStart, LowerWallBelowThePackingRuns) {
  const TempDir dir;
  const std::string input =
      dir.write("in.toml", short_bar_with("[walls.z_lower]\nposition = -0.01\n[walls.z_upper]\n"));
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out, "--set", "run.duration=2e-6",
                                       "--set", "output.interval=1e-6"});
  EXPECT_EQ(o.status, 0) << o;
  EXPECT_TRUE(claims_complete(out));
}

// A packing file of the reference bar, periodic along x and y, loaded by an input that
// declares no periodic axis (so the input's own rule lets an x wall through).
TEST(CliWallStart, WallOnAPeriodicAxisOfAPackingFileIsRefused) {
  const TempDir dir;
  const std::string relax_input =
      dir.write("relax.toml", with_line(reference_input(), "layers = 200", "layers = 12"));
  const std::string packing = dir.path("packing.h5");
  const Outcome relaxed =
      run_granwave(dir, {"relax", relax_input, "--out", packing, "--set", "output.progress=false"});
  ASSERT_EQ(relaxed.status, 0) << relaxed;

  std::string text =
      with_line(reference_input(), "type = \"fcc\"", "type = \"file\"\npath = \"" + packing + "\"");
  for (const char* line :
       {"radius = 1.0e-3", "nx = 4", "ny = 4", "layers = 200", "overlap = 1.0e-6"})
    text = with_line(text, line, "");
  text = with_line(text, "periodic = [\"x\", \"y\"]", "periodic = []");
  text = with_line(text, "fixed_layers = [0, -1]", "fixed_layers = []");
  text += "\n[walls.x_lower]\n";
  const std::string input = dir.write("in.toml", text);
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out});
  EXPECT_INPUT_ERROR(o, dir, out, input, line_number(text, "[walls.x_lower]"), "walls.x_lower");
  EXPECT_TRUE(Contains(o.err, "the packing is periodic along x")) << o;
  expect_no_complete_output(dir, out, {packing});
}

}  // namespace
}  // namespace granwave::cli_test
