// Files that cannot be read at all (missing, a directory, not the format asked for) give the
// same answer from every reader: exit 2 and a message naming the file (issue 15, case 8:
// one exit-code policy). Messages name the option the user typed, never a --set made for
// them (--out, --field, an ensemble's own seeds).
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace granwave::cli_test {
namespace {

// A path of each unreadable kind, made in `dir`.
std::vector<std::string> unreadable_paths(const TempDir& dir) {
  const std::string missing = dir.path("missing.h5");
  const std::string folder = dir.path("folder.h5");
  fs::create_directory(folder);
  const std::string text = dir.path("text.h5");
  std::ofstream(text) << "not = 'an HDF5 file'\n";
  const std::string empty = dir.path("empty.h5");
  std::ofstream{empty};
  return {missing, folder, text, empty};
}

void expect_refused_naming(const Outcome& o, const std::string& path) {
  EXPECT_TRUE(o.exited) << o;
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, path)) << o;
  EXPECT_FALSE(Contains(o.err, "internal error")) << o;
}

TEST(UnreadableFiles, EveryHdf5ReaderRefusesWithExitTwo) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  for (const std::string& path : unreadable_paths(dir)) {
    SCOPED_TRACE(path);
    expect_refused_naming(run_granwave(dir, {"analyze", path}), path);
    expect_refused_naming(run_granwave(dir, {"run", input, "--resume", "--out", path}), path);
    const std::string packing = "packing.path=\"" + path + "\"";  // no quotes in path
    for (const char* command : {"run", "relax"})
      expect_refused_naming(run_granwave(dir, {command, input, "--out", dir.path("o.h5"), "--set",
                                               "packing.type=\"file\"", "--set", packing}),
                            path);
    expect_no_complete_output(dir, dir.path("o.h5"), {input});
  }
}

TEST(UnreadableFiles, EveryInputReaderRefusesWithExitTwo) {
  const TempDir dir;
  const std::string out = dir.path("o.h5");
  for (const std::string& path : unreadable_paths(dir)) {
    if (path.ends_with("empty.h5")) continue;  // an empty TOML file is the default input
    SCOPED_TRACE(path);
    for (const char* command : {"run", "relax", "lattice", "eigen"})
      expect_refused_naming(run_granwave(dir, {command, path, "--out", out}), path);
    for (const char* command : {"ensemble", "modes"})
      expect_refused_naming(run_granwave(dir, {command, path, "--realizations", "2", "--out", out}),
                            path);
  }
}

TEST(UnreadableFiles, MessagesNameTheOptionTyped) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  const std::string out = dir.path("nothing-here.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--resume", "--out", out});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "(from --out " + out + ")")) << o;
  EXPECT_FALSE(Contains(o.err, "--set")) << o;
}

TEST(UnreadableFiles, AnEnsemblePartFromAnotherInputIsNamedWithTheDifference) {
  const TempDir dir;
  const std::string out = dir.path("e.h5");
  const std::vector<std::string> small = {"--set", "packing.layers=12", "--set",
                                          "run.duration=5e-5"};
  std::vector<std::string> first = {"ensemble", poly_input(), "--realizations", "1", "--out", out};
  first.insert(first.end(), small.begin(), small.end());
  ASSERT_EQ(run_granwave(dir, first).status, 0);
  std::vector<std::string> changed = first;
  changed.insert(changed.end(), {"--set", "contact.kn=2e5"});
  fs::remove(out);  // the parts stay, as after a killed job
  const Outcome o = run_granwave(dir, changed);
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "file error: " + out + ".parts/realization_00000.h5")) << o;
  EXPECT_TRUE(Contains(o.err, "kn = ")) << o;  // the line that differs
  EXPECT_TRUE(Contains(o.err, "remove " + out + ".parts")) << o;
  EXPECT_FALSE(Contains(o.err, "--set packing.polydispersity.seed")) << o;
  EXPECT_FALSE(fs::exists(out)) << o;
}

}  // namespace
}  // namespace granwave::cli_test
