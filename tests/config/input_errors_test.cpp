// Bad inputs: every error names the file, the line (0 for --set or absent keys) and the key,
// and what() is a complete line a user can act on.
#include <gtest/gtest.h>

#include "config/temp_input.hpp"
#include "granwave/config/input.hpp"

namespace granwave {
namespace {

using test_support::Contains;
using test_support::load_error;
using test_support::StartsWith;
using test_support::TempDir;

TEST(InputError, ComposesTheMessageFromItsParts) {
  EXPECT_STREQ(InputError("in.toml", 7, "packing.nx", "must be >= 1").what(),
               "in.toml:7: key 'packing.nx': must be >= 1");
  EXPECT_STREQ(InputError("in.toml", 0, "packing.nx", "must be >= 1").what(),
               "in.toml: key 'packing.nx': must be >= 1");
  EXPECT_STREQ(InputError("in.toml", 0, "", "cannot open").what(), "in.toml: cannot open");
  const InputError error("a.toml", 3, "run.dt", "x");
  EXPECT_EQ(error.file(), "a.toml");
  EXPECT_EQ(error.line(), 3);
  EXPECT_EQ(error.key(), "run.dt");
}

TEST(InputErrors, MissingFile) {
  const TempDir dir;
  const std::string file = dir.path("does-not-exist.toml");
  const InputError error = load_error(file);
  EXPECT_EQ(error.file(), file);
  EXPECT_EQ(error.line(), 0);
  EXPECT_EQ(error.key(), "");
  EXPECT_TRUE(StartsWith(error.what(), file + ": cannot open input file"));
}

TEST(InputErrors, DirectoryIsNotAnInputFile) {
  const TempDir dir;
  EXPECT_TRUE(Contains(load_error(dir.path("")).what(), "cannot open input file"));
}

TEST(InputErrors, SyntaxErrorNamesItsLine) {
  const TempDir dir;
  const std::string file = dir.write("in.toml", "[packing]\nnx = 4\nny = = 4\n");
  const InputError error = load_error(file);
  EXPECT_EQ(error.line(), 3);
  EXPECT_TRUE(StartsWith(error.what(), file + ":3: TOML syntax error"));
}

TEST(InputErrors, UnknownKeyNamesKeyAndLineAndSuggests) {
  const TempDir dir;
  const std::string file = dir.write("in.toml", "[contact]\nkn = 1e5\n\nknn = 2e5\n");
  const InputError error = load_error(file);
  EXPECT_EQ(error.key(), "contact.knn");
  EXPECT_EQ(error.line(), 4);
  EXPECT_TRUE(StartsWith(error.what(), file + ":4: key 'contact.knn': unknown key"));
  EXPECT_TRUE(Contains(error.what(), "did you mean 'contact.kn'?"));
}

TEST(InputErrors, KeyInTheWrongTableIsUnknownAndPointsToTheRightOne) {
  const TempDir dir;
  const InputError error = load_error(dir.write("in.toml", "[packing]\ndensity = 2000.0\n"));
  EXPECT_EQ(error.key(), "packing.density");
  EXPECT_EQ(error.line(), 2);
  EXPECT_TRUE(Contains(error.what(), "did you mean 'particles.density'?"));
}

TEST(InputErrors, FirstUnknownKeyInTheFileIsReported) {
  const TempDir dir;
  const InputError error =
      load_error(dir.write("in.toml", "[run]\nzzz = 1\n[contact]\naaa = 2\nbbb = 3\n"));
  EXPECT_EQ(error.key(), "run.zzz");
  EXPECT_EQ(error.line(), 2);
  EXPECT_TRUE(Contains(error.what(), "and 2 more unknown keys"));
}

TEST(InputErrors, UnknownTable) {
  const TempDir dir;
  const std::string file =
      dir.write("in.toml", "[particles]\ndensity = 2000.0\n[contacts]\nkn = 1\n");
  const InputError error = load_error(file);
  EXPECT_EQ(error.key(), "contacts");
  EXPECT_EQ(error.line(), 3);
  EXPECT_TRUE(StartsWith(error.what(), file + ":3: key 'contacts': unknown table"));
  EXPECT_TRUE(Contains(error.what(), "did you mean 'contact'?"));
}

TEST(InputErrors, UnknownNestedTable) {
  const TempDir dir;
  const InputError error = load_error(dir.write("in.toml", "[packing.poly]\nseed = 2\n"));
  EXPECT_EQ(error.key(), "packing.poly");
  EXPECT_EQ(error.line(), 1);
}

TEST(InputErrors, ValueWhereATableIsExpected) {
  const TempDir dir;
  const InputError error = load_error(dir.write("in.toml", "packing = 3\n"));
  EXPECT_EQ(error.key(), "packing");
  EXPECT_EQ(error.line(), 1);
  EXPECT_TRUE(Contains(error.what(), "expected a table, got integer 3"));
}

TEST(InputErrors, StringWhereAnIntegerIsExpected) {
  const TempDir dir;
  const std::string file = dir.write("in.toml", "[packing]\nnx = \"four\"\n");
  const InputError error = load_error(file);
  EXPECT_EQ(error.key(), "packing.nx");
  EXPECT_EQ(error.line(), 2);
  EXPECT_TRUE(
      StartsWith(error.what(), file + ":2: key 'packing.nx': expected an integer, got string"));
}

TEST(InputErrors, FloatWhereAnIntegerIsExpected) {
  const TempDir dir;
  const InputError error = load_error(dir.write("in.toml", "[packing]\n\nlayers = 200.0\n"));
  EXPECT_EQ(error.key(), "packing.layers");
  EXPECT_EQ(error.line(), 3);
  EXPECT_TRUE(Contains(error.what(), "expected an integer, got floating-point 200"));
}

TEST(InputErrors, StringWhereANumberIsExpected) {
  const TempDir dir;
  const InputError error = load_error(dir.write("in.toml", "[contact]\nkn = \"1e5\"\n"));
  EXPECT_EQ(error.key(), "contact.kn");
  EXPECT_TRUE(Contains(error.what(), "expected a number, got string \"1e5\""));
}

TEST(InputErrors, VectorMustHaveThreeNumbers) {
  const TempDir dir;
  const InputError short_vector =
      load_error(dir.write("a.toml", "[source]\nvelocity = [0.0, 0.01]\n"));
  EXPECT_EQ(short_vector.key(), "source.velocity");
  EXPECT_TRUE(Contains(short_vector.what(), "expected an array of 3 numbers"));
  const InputError bad_entry =
      load_error(dir.write("b.toml", "[source]\nangular_velocity = [0, \"z\", 1]\n"));
  EXPECT_EQ(bad_entry.key(), "source.angular_velocity");
  EXPECT_EQ(bad_entry.line(), 2);
  EXPECT_TRUE(Contains(bad_entry.what(), "expected a number, got string"));
}

TEST(InputErrors, OutOfRangeNamesKeyLineAndValue) {
  const TempDir dir;
  const std::string file = dir.write("in.toml", "[particles]\ndensity = -1.0\n");
  const InputError error = load_error(file);
  EXPECT_EQ(error.key(), "particles.density");
  EXPECT_EQ(error.line(), 2);
  EXPECT_EQ(std::string(error.what()),
            file + ":2: key 'particles.density': must be > 0, got floating-point -1");
}

TEST(InputErrors, BadListEntryIsReportedAtItsOwnLine) {
  const TempDir dir;
  const InputError error =
      load_error(dir.write("in.toml", "[packing]\nfixed_layers = [\n  0,\n  500,\n]\n"));
  EXPECT_EQ(error.key(), "packing.fixed_layers");
  EXPECT_EQ(error.line(), 4);
  EXPECT_TRUE(Contains(error.what(), "entry 500 is outside"));
}

TEST(InputErrors, DefaultValueBrokenByAnotherKeyIsNamed) {
  const TempDir dir;
  const InputError error = load_error(dir.write("in.toml", "[packing]\nradius = 1e-7\n"));
  EXPECT_EQ(error.key(), "packing.overlap");
  EXPECT_EQ(error.line(), 0);
  EXPECT_TRUE(Contains(error.what(), "not set; the default value does not qualify"));
}

TEST(InputErrors, BadEnumListsTheChoices) {
  const TempDir dir;
  const std::string file = dir.write("in.toml", "[contact]\nnormal = \"hooke\"\n");
  const InputError error = load_error(file);
  EXPECT_EQ(error.key(), "contact.normal");
  EXPECT_EQ(error.line(), 2);
  EXPECT_TRUE(StartsWith(error.what(), file + ":2: key 'contact.normal': must be one of "
                                              "\"linear\", \"hertz\", \"luding\""));
  EXPECT_EQ(load_error(dir.write("a.toml", "[packing]\ntype = \"bcc\"\n")).key(), "packing.type");
  EXPECT_EQ(load_error(dir.write("b.toml", "[source]\ntype = \"pulse\"\n")).key(), "source.type");
}

TEST(InputErrors, MissingPackingFileNamesPackingPath) {
  const TempDir dir;
  const std::string file =
      dir.write("in.toml", "[packing]\ntype = \"file\"\npath = \"no-such-packing.h5\"\n");
  const InputError error = load_error(file);
  EXPECT_EQ(error.key(), "packing.path");
  EXPECT_EQ(error.line(), 3);
  EXPECT_TRUE(Contains(error.what(), "no-such-packing.h5"));
}

TEST(InputErrors, PackingPathRequiredForTypeFile) {
  const TempDir dir;
  const InputError error = load_error(dir.write("in.toml", "[packing]\n\ntype = \"file\"\n"));
  EXPECT_EQ(error.key(), "packing.path");
  EXPECT_EQ(error.line(), 3);  // the line that asked for a file
  EXPECT_TRUE(Contains(error.what(), "is required"));
}

TEST(InputErrors, StandingWaveNeedsModes) {
  const TempDir dir;
  const InputError error = load_error(dir.write("in.toml", "[source]\ntype = \"standing_wave\"\n"));
  EXPECT_EQ(error.key(), "source.modes");
  EXPECT_EQ(error.line(), 2);
}

TEST(SetErrors, UnknownKeySaysItCameFromSet) {
  const TempDir dir;
  const std::string file = dir.write("in.toml", "[contact]\nkn = 1e5\n");
  const InputError error = load_error(file, {"contact.knn=2e5"});
  EXPECT_EQ(error.file(), file);
  EXPECT_EQ(error.key(), "contact.knn");
  EXPECT_EQ(error.line(), 0);
  EXPECT_TRUE(StartsWith(error.what(), file + ": key 'contact.knn': unknown key"));
  EXPECT_TRUE(Contains(error.what(), "--set contact.knn=2e5"));
}

TEST(SetErrors, UnknownTableSaysItCameFromSet) {
  const TempDir dir;
  const InputError error = load_error(dir.write("in.toml", ""), {"plotting.window=3"});
  EXPECT_EQ(error.key(), "plotting");
  EXPECT_EQ(error.line(), 0);
  EXPECT_TRUE(Contains(error.what(), "unknown table"));
  EXPECT_TRUE(Contains(error.what(), "--set plotting.window=3"));
}

TEST(SetErrors, FileErrorsComeBeforeSetErrors) {
  const TempDir dir;
  const InputError error = load_error(dir.write("in.toml", "\n[run]\nzzz = 1\n"), {"run.aaa=1"});
  EXPECT_EQ(error.key(), "run.zzz");
  EXPECT_EQ(error.line(), 3);
}

TEST(SetErrors, WrongTypeAndRangeSayTheyCameFromSet) {
  const TempDir dir;
  const std::string file = dir.write("in.toml", "[packing]\nnx = 4\n");
  const InputError type = load_error(file, {"packing.nx=abc"});
  EXPECT_EQ(type.key(), "packing.nx");
  EXPECT_EQ(type.line(), 0);
  EXPECT_TRUE(Contains(type.what(), "expected an integer, got string \"abc\""));
  EXPECT_TRUE(Contains(type.what(), "--set packing.nx=abc"));

  const InputError range = load_error(file, {"packing={nx = 0}"});
  EXPECT_EQ(range.key(), "packing.nx");
  EXPECT_EQ(range.line(), 0);
  EXPECT_TRUE(Contains(range.what(), "--set packing={nx = 0}"));
}

TEST(SetErrors, MalformedOverrides) {
  const TempDir dir;
  const std::string file = dir.write("in.toml", "[packing]\nnx = 4\n");
  EXPECT_TRUE(Contains(load_error(file, {"packing.nx"}).what(), "expected key=value"));
  EXPECT_EQ(load_error(file, {"packing..nx=3"}).key(), "packing..nx");
  const InputError through_value = load_error(file, {"packing.nx.x=1"});
  EXPECT_EQ(through_value.key(), "packing.nx");
  EXPECT_TRUE(Contains(through_value.what(), "not a table"));
}

}  // namespace
}  // namespace granwave
