// A protocol's chain of stages (docs/tablets.md): `granwave run --final-packing P.h5` of a
// walled input, then a second `run` from P.h5 (packing.type = "file"). The second run's walls
// start exactly where the first ended, a pressure wall keeps its velocity (its saved state
// continues), and the packing file holds what docs/file-format.md says: the walls' names,
// their state with the walls' work, the same as the run's final /checkpoint, and each
// particle's wall history. A wall the second input places itself starts fresh.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"
#include "granwave/io/checkpoint.hpp"
#include "granwave/io/packing_file.hpp"

namespace granwave::cli_test {
namespace {

const std::vector<std::string> kWalls = {"x_lower", "x_upper", "y_lower",
                                         "y_upper", "z_lower", "z_upper"};

std::string walled_box() {
  return read_text(std::string(GRANWAVE_SOURCE_DIR) + "/tests/parallel/walled_loose_box.toml");
}

// The walled box's input with its [packing] table replaced by the packing file `path`.
std::string from_packing_file(const std::string& path) {
  const std::string text = walled_box();
  const auto begin = text.find("[packing]");
  const auto end = text.find("[contact]");
  return text.substr(0, begin) + "[packing]\ntype = \"file\"\npath = \"" + path +
         "\"\nperiodic = []\nfixed_layers = []\n\n" + text.substr(end);
}

const std::vector<double>& series(const RunFileContents& run, const std::string& name) {
  for (std::size_t k = 0; k < run.global_fields.size(); ++k)
    if (run.global_fields[k] == name) return run.global_data[k];
  ADD_FAILURE() << "no /signals/global/" << name;
  static const std::vector<double> none(1, 0.0);
  return none;
}

class WallChain : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const std::string first = dir_->write("first.toml", walled_box());
    const Outcome a =
        run_granwave(*dir_, {"run", first, "--out", dir_->path("first.h5"), "--final-packing",
                             dir_->path("P.h5"), "--set", "run.duration=1.2e-4", "--set",
                             "output.checkpoint_every=7"});
    ASSERT_EQ(a.status, 0) << a;
    const std::string second = dir_->write("second.toml", from_packing_file(dir_->path("P.h5")));
    // Three samples: long enough to see the walls start (FromRestAgainstPressedWalls below
    // runs longer).
    const Outcome b = run_granwave(
        *dir_, {"run", second, "--out", dir_->path("second.h5"), "--set", "run.duration=6e-6"});
    ASSERT_EQ(b.status, 0) << b;
  }
  static void TearDownTestSuite() { delete dir_; }
  static TempDir* dir_;
};
TempDir* WallChain::dir_ = nullptr;

TEST_F(WallChain, PackingFileHoldsTheWallsFinalState) {
  const PackingFileRecord p = read_packing_file(dir_->path("P.h5"));
  EXPECT_EQ(p.state.wall_names, "x_lower,x_upper,y_lower,y_upper,z_lower,z_upper");
  ASSERT_EQ(p.state.wall_state.size(), 3 * kWalls.size() + 1);
  const RunFileContents first = read_run_file(dir_->path("first.h5"));
  for (std::size_t w = 0; w < kWalls.size(); ++w) {
    EXPECT_EQ(p.state.wall_state[3 * w], series(first, "wall_" + kWalls[w] + "_position").back())
        << kWalls[w];
    EXPECT_EQ(p.state.wall_state[3 * w + 1],
              series(first, "wall_" + kWalls[w] + "_velocity").back())
        << kWalls[w];
  }
  // The pressed walls have done work on the gas; the last value is that work.
  EXPECT_GT(p.state.wall_state.back(), 0.0);
  // The run's final checkpoint is the same state, bit for bit.
  const CheckpointRecord c = read_checkpoint(dir_->path("first.h5"));
  EXPECT_EQ(c.wall_names, p.state.wall_names);
  EXPECT_EQ(c.wall_state, p.state.wall_state);
  EXPECT_EQ(c.wall_history, p.state.wall_history);
  // Luding: delta_max and the tangential spring (4 values) for the three walls with kt > 0
  // (x_lower, z_lower, z_upper), delta_max only for the three frictionless ones.
  EXPECT_EQ(p.state.wall_history_size, 3 * 5 + 3 * 1);
  ASSERT_EQ(p.state.wall_history.size(),
            p.state.radius.size() * static_cast<std::size_t>(p.state.wall_history_size));
  std::size_t nonzero = 0;
  for (double h : p.state.wall_history) nonzero += h != 0.0 ? 1 : 0;
  EXPECT_GT(nonzero, 0u) << "no particle touches a wall at the end of the first run";
}

TEST_F(WallChain, SecondRunsWallsStartWhereTheFirstEnded) {
  const RunFileContents first = read_run_file(dir_->path("first.h5"));
  const RunFileContents second = read_run_file(dir_->path("second.h5"));
  for (const std::string& wall : kWalls) {
    const std::string name = "wall_" + wall + "_position";
    EXPECT_EQ(series(second, name).front(), series(first, name).back()) << wall;
  }
  // The pressure walls x_upper and z_upper moved in the first run and go on moving with
  // their saved velocity; a fresh wall would start at rest.
  for (const std::string wall : {"x_upper", "z_upper"}) {
    const std::string position = "wall_" + wall + "_position";
    EXPECT_NE(series(first, position).front(), series(first, position).back()) << wall;
    const std::string velocity = "wall_" + wall + "_velocity";
    EXPECT_NE(series(first, velocity).back(), 0.0) << wall;
    EXPECT_EQ(series(second, velocity).front(), series(first, velocity).back()) << wall;
  }
}

// Control: the same packing file with x_upper placed by the input (0.1 mm further out than
// the first run left it): that wall starts fresh there, at rest, the others continue.
TEST_F(WallChain, PlacedWallStartsFresh) {
  const RunFileContents first = read_run_file(dir_->path("first.h5"));
  const double end = series(first, "wall_x_upper_position").back();
  const std::string input = dir_->write("placed.toml", from_packing_file(dir_->path("P.h5")));
  const std::string out = dir_->path("placed.h5");
  char position[64];
  std::snprintf(position, sizeof position, "walls.x_upper.position=%.17g", end + 1e-4);
  const Outcome o = run_granwave(
      *dir_, {"run", input, "--out", out, "--set", "run.duration=6e-6", "--set", position});
  ASSERT_EQ(o.status, 0) << o;
  const RunFileContents placed = read_run_file(out);
  EXPECT_NEAR(series(placed, "wall_x_upper_position").front(), end + 1e-4, 1e-9);
  EXPECT_EQ(series(placed, "wall_x_upper_velocity").front(), 0.0);
  EXPECT_EQ(series(placed, "wall_z_upper_velocity").front(),
            series(first, "wall_z_upper_velocity").back());
}

// A packing file starts from rest with its particles still pressed against the walls (here
// about 5e-4 J in 12 wall contacts against 2.2e-4 J in the pairs); as those contacts
// relax, their energy becomes kinetic energy. The energy monitor counts the wall contacts'
// energy, so this is no blow-up (it stopped the run at step 50 when it did not).
TEST_F(WallChain, FromRestAgainstPressedWallsIsNoBlowUp) {
  const std::string input = dir_->write("long.toml", from_packing_file(dir_->path("P.h5")));
  const Outcome o = run_granwave(
      *dir_, {"run", input, "--out", dir_->path("long.h5"), "--set", "run.duration=1e-4"});
  EXPECT_EQ(o.status, 0) << o;
}

// A wall that was pressure-controlled in the first run and is fixed in the next (as the z
// walls from tablet stage 3 to 4) starts at rest where it stood: had it kept its saved
// velocity (-0.58 m/s here), its contacts' dashpots and friction would act as if it moved.
TEST_F(WallChain, FixedWallFromAPressureWallIsAtRest) {
  std::string text = from_packing_file(dir_->path("P.h5"));
  const std::string pressure =
      "[walls.x_upper]\ncontrol = \"pressure\"\npressure = 2.0e4\nmass = 1.0e-4\n"
      "damping = 0.01\n";
  ASSERT_NE(text.find(pressure), std::string::npos);
  text.replace(text.find(pressure), pressure.size(), "[walls.x_upper]\n");
  const std::string input = dir_->write("fixed.toml", text);
  const std::string out = dir_->path("fixed.h5");
  const Outcome o = run_granwave(*dir_, {"run", input, "--out", out, "--set", "run.duration=6e-6"});
  ASSERT_EQ(o.status, 0) << o;
  const RunFileContents fixed = read_run_file(out);
  const RunFileContents first = read_run_file(dir_->path("first.h5"));
  EXPECT_EQ(series(fixed, "wall_x_upper_position").front(),
            series(first, "wall_x_upper_position").back());
  for (double v : series(fixed, "wall_x_upper_velocity")) EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace granwave::cli_test
