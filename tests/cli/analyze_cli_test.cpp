// `granwave analyze` from outside: a short run analysed, the /analysis group it writes, the
// --json object (checked with Python's json module), and its bad-input handling.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/cli_support.hpp"
#include "granwave/io/hdf5_io.hpp"

namespace granwave::cli_test {
namespace {

// A 40-layer bar for 0.25 ms: the front reaches the far end, so there is a window to find.
std::string short_run(const TempDir& dir) {
  const std::string input = dir.write("in.toml", reference_input());
  const std::string out = dir.path("run.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out, "--set", "packing.layers=40",
                                       "--set", "run.duration=2.5e-4"});
  EXPECT_EQ(o.status, 0) << o;
  return out;
}

const std::vector<std::string> kShortBar = {"--set", "analysis.fit_layers=[5,30]"};

std::vector<std::string> analyze(const std::string& file, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"analyze", file};
  args.insert(args.end(), kShortBar.begin(), kShortBar.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(AnalyzeCli, WritesAnalysisGroupAndSummary) {
  const TempDir dir;
  const std::string file = short_run(dir);
  const Outcome o = run_granwave(dir, analyze(file));
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, "dispersion: omega0"));
  EXPECT_TRUE(Contains(o.out, "layers 5..30"));
  {
    h5::ScopedErrorSilence silence;
    h5::File f = h5::open_file(file, H5F_ACC_RDONLY);
    ASSERT_TRUE(h5::has_link(f.get(), "analysis"));
    EXPECT_FALSE(h5::has_link(f.get(), "analysis_new"));
    h5::Group g = h5::open_group(f.get(), "analysis");
    for (const char* name : {"tof", "dispersion", "frequency_space", "srt", "stiffness"})
      EXPECT_TRUE(h5::has_link(g.get(), name)) << name;
    h5::Group d = h5::open_group(g.get(), "dispersion");
    std::vector<hsize_t> dims;
    h5::read_dataset<double>(d.get(), "amplitude", &dims);
    ASSERT_EQ(dims.size(), 2u);
    EXPECT_EQ(dims[1], 40u);  // every layer
    EXPECT_GT(h5::read_double_attribute(d.get(), "omega0"), 0.0);
  }  // closed: HDF5 locks the file against the writer of the next analyze
  // The run stays complete; a second analyze replaces the first.
  EXPECT_TRUE(claims_complete(file));
  EXPECT_EQ(run_granwave(dir, analyze(file)).status, 0);
}

TEST(AnalyzeCli, JsonHasTheDocumentedKeys) {
  const TempDir dir;
  const std::string file = short_run(dir);
  const Outcome o = run_granwave(dir, analyze(file, {"--json"}));
  ASSERT_EQ(o.status, 0) << o;
  const std::string json = dir.write("out.json", o.out);
  const std::string check =
      "import json,sys; d=json.load(open(sys.argv[1]));"
      "keys=[d['tof']['speed_peak'],d['tof']['speed_5'],d['tof']['speed_10'],"
      "d['tof']['speed_zero'],d['dispersion']['omega0'],d['dispersion']['speed_k0'],"
      "d['stiffness']['vp_z'],d['stiffness']['vs_z'],d['srt']['vp_low'],"
      "d['srt']['inv_q_mean'],d['damping_ratio']];"
      "assert all(isinstance(k,float) for k in keys), keys;"
      "C=d['stiffness']['C']; assert len(C)==3 and all(len(C[a][b][c])==3 "
      "for a in range(3) for b in range(3) for c in range(3));"
      "assert abs(C[2][2][2][2]/C[2][0][2][0]-2)<1e-6;"
      "assert 150 < d['tof']['speed_peak'] < 260, d['tof']";
  const int status =
      std::system(("python3 -c " + shell_quote(check) + " " + shell_quote(json)).c_str());
  EXPECT_EQ(status, 0) << o.out;
}

TEST(AnalyzeCli, BadAnalysisKeysAreInputErrors) {
  const TempDir dir;
  const std::string file = short_run(dir);
  Outcome o = run_granwave(dir, analyze(file, {"--set", "analysis.srt_layers=[10,50]"}));
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "key 'analysis.srt_layers'"));
  EXPECT_TRUE(Contains(o.err, "outside the bar's 40 layers"));
  o = run_granwave(dir, analyze(file, {"--set", "analysis.phi=-1"}));
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "key 'analysis.phi': must be > 0"));
  o = run_granwave(dir, analyze(file, {"--set", "analysis.bogus=1"}));
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "analysis.bogus"));
  o = run_granwave(dir, analyze(file, {"--set", "contact.kn=1"}));
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "analyze accepts only analysis.* overrides"));
  o = run_granwave(dir, {"analyze", dir.path("missing.h5")});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "missing.h5: cannot open run file"));
  o = run_granwave(dir, {"analyze"});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "analyze needs a run file"));
  // None of these left a partial analysis behind.
  h5::ScopedErrorSilence silence;
  h5::File f = h5::open_file(file, H5F_ACC_RDONLY);
  EXPECT_FALSE(h5::has_link(f.get(), "analysis"));
  EXPECT_FALSE(h5::has_link(f.get(), "analysis_new"));
}

TEST(AnalyzeCli, SettingsFromTheRunInput) {
  // An [analysis] table in the run's input is stored with it and used by analyze.
  const TempDir dir;
  const std::string input =
      dir.write("in.toml", reference_input() + "\n[analysis]\nfit_layers = [6, 25]\n");
  const std::string out = dir.path("run.h5");
  ASSERT_EQ(run_granwave(dir, {"run", input, "--out", out, "--set", "packing.layers=40", "--set",
                               "run.duration=2.5e-4"})
                .status,
            0);
  const Outcome o = run_granwave(dir, {"analyze", out});
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, "layers 6..25"));
}

TEST(AnalyzeCli, Help) {
  const TempDir dir;
  const Outcome o = run_granwave(dir, {"analyze", "--help"});
  EXPECT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, "usage: granwave analyze FILE.h5 [--set key=value]... [--json]"));
}

}  // namespace
}  // namespace granwave::cli_test
