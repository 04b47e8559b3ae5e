// `granwave lattice` from outside: it reads the same input as `run` (with --set), prints
// the documented JSON, writes the documented HDF5 layout, and refuses bad input with
// exit status 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"
#include "granwave/io/hdf5_io.hpp"

namespace granwave::cli_test {
namespace {

std::string p_wave_input() { return std::string(GRANWAVE_SOURCE_DIR) + "/inputs/fcc_p_wave.toml"; }

// The numbers of the JSON array or value that follows "key": (flat; nested brackets are
// skipped over).
std::vector<double> json_numbers(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  EXPECT_NE(at, std::string::npos) << "no " << key << " in " << json.substr(0, 200);
  std::vector<double> out;
  if (at == std::string::npos) return out;
  std::size_t i = at + key.size() + 3;
  int depth = 0;
  while (i < json.size()) {
    const char c = json[i];
    if (c == '[') {
      ++depth;
      ++i;
    } else if (c == ']') {
      if (--depth <= 0) break;
      ++i;
    } else if (c == ',' || c == ' ') {
      if (depth == 0 && c == ',') break;
      ++i;
    } else if (c == '}') {
      break;
    } else {
      char* end = nullptr;
      out.push_back(std::strtod(json.c_str() + i, &end));
      if (end == json.c_str() + i) break;
      i = end - json.c_str();
      if (depth == 0) break;
    }
  }
  return out;
}

TEST(CliLattice, JsonAndFileForTheFrictionalReferenceLattice) {
  const TempDir dir;
  const std::string out = dir.path("f.h5");
  const Outcome o = run_granwave(dir, {"lattice", p_wave_input(), "--set", "contact.kt=2e4",
                                       "--out", out, "--json", "--points", "51"});
  ASSERT_EQ(o.status, 0) << o;
  const std::vector<double> k = json_numbers(o.out, "k");
  const std::vector<double> f = json_numbers(o.out, "f");
  ASSERT_EQ(k.size(), 51u);
  ASSERT_EQ(f.size(), 51u * 6u);
  EXPECT_TRUE(Contains(o.out, "\"labels\": [\"P\", \"S\", \"S\", \"R_s\", \"R_s\", \"R_p\"]"));
  // validation.md: the frictionless slopes times sqrt(1 + 0.2), with s = 2a - delta.
  const double s = 2e-3 - 1e-6, mass = 2000.0 * 4.0 / 3.0 * M_PI * 1e-9;
  const double vp = s * std::sqrt(1e5 / mass) * std::sqrt(1.2);
  ASSERT_EQ(json_numbers(o.out, "P").size(), 1u);
  EXPECT_NEAR(json_numbers(o.out, "P")[0], vp, 1e-6 * vp);
  EXPECT_NEAR(json_numbers(o.out, "S")[0], vp / std::sqrt(2.0), 1e-6 * vp);
  EXPECT_NEAR(k.back(), M_PI / (s / std::sqrt(2.0)), 1e-6);
  EXPECT_NEAR(f[50 * 6], 54e3, 0.5e3);  // P at the zone edge (validation.md)

  // The file: same numbers, complete, with the input after overrides.
  h5::ScopedErrorSilence quiet;
  const h5::File file = h5::open_file(out, H5F_ACC_RDONLY);
  EXPECT_EQ(h5::read_int64_attribute(file.get(), "complete"), 1);
  EXPECT_TRUE(Contains(h5::read_string_attribute(file.get(), "input"), "kt = 20000"));
  const h5::Group g = h5::open_group(file.get(), "lattice");
  std::vector<hsize_t> dims;
  const auto frequency = h5::read_dataset<double>(g.get(), "frequency", &dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{51, 6}));
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_DOUBLE_EQ(frequency[i], f[i]);
  const auto content = h5::read_dataset<double>(g.get(), "content", &dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{51, 6, 6}));
  EXPECT_NEAR(content[(50 * 6 + 0) * 6 + 2], 1.0, 1e-9);  // P is u_z
  EXPECT_EQ(h5::read_string_attribute(g.get(), "labels"), "P S S R_s R_s R_p");
  EXPECT_NEAR(h5::read_double_attribute(g.get(), "slope_P"), vp, 1e-6 * vp);
  EXPECT_FALSE(std::filesystem::exists(out + ".partial"));
}

TEST(CliLattice, SummaryWithoutJson) {
  const TempDir dir;
  const Outcome o = run_granwave(dir, {"lattice", p_wave_input(), "--direction", "1,0,0"});
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, "long-wave slopes: P"));
  EXPECT_TRUE(Contains(o.out, "direction (1, 0, 0)"));
}

TEST(CliLattice, HelpExitsZero) {
  const TempDir dir;
  const Outcome o = run_granwave(dir, {"lattice", "--help"});
  EXPECT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, "usage: granwave lattice INPUT.toml"));
}

TEST(CliLattice, UsageErrors) {
  const TempDir dir;
  for (const auto& [args, problem] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"lattice"}, "lattice needs an INPUT.toml"},
           {{"lattice", p_wave_input(), "--points", "1"}, "--points needs an integer"},
           {{"lattice", p_wave_input(), "--direction", "0,0,0"}, "--direction needs three numbers"},
           {{"lattice", p_wave_input(), "--direction", "1,2"},
            "--direction needs three numbers"}}) {
    const Outcome o = run_granwave(dir, args);
    EXPECT_EQ(o.status, 2) << o;
    EXPECT_TRUE(Contains(o.err, "granwave: usage error: " + problem));
  }
}

TEST(CliLattice, BadInputNamesFileLineAndKey) {
  const TempDir dir;
  const std::string text =
      with_line(reference_input(), "normal = \"linear\"",
                "normal = \"luding\"\nk1 = 1e5\nk2 = 2e5\nkc = 0.0\nphi_f = 0.05");
  const std::string input = dir.write("in.toml", text);
  const std::string out = dir.path("out.h5");
  const Outcome o = run_granwave(dir, {"lattice", input, "--out", out});
  EXPECT_INPUT_ERROR(o, dir, out, input, line_number(text, "normal = \"luding\""),
                     "contact.normal");
  EXPECT_FALSE(std::filesystem::exists(out));

  const Outcome set =
      run_granwave(dir, {"lattice", input, "--set", "packing.type=random_loose", "--out", out});
  EXPECT_EQ(set.status, 2) << set;
  EXPECT_TRUE(Contains(set.err, "key 'packing.type'")) << set;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace granwave::cli_test
