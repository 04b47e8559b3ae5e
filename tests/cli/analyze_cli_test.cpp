// `granwave analyze` from outside: a short run analysed with the defaults its length gives,
// the analysis file it writes beside the run, the --json object (checked with Python's
// json module), and its bad-input handling.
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

std::vector<std::string> analyze(const std::string& file, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"analyze", file};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(AnalyzeCli, WritesTheAnalysisFileBesideTheRun) {
  const TempDir dir;
  const std::string file = short_run(dir);
  const Outcome o = run_granwave(dir, analyze(file));
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, "dispersion: omega0"));
  EXPECT_TRUE(Contains(o.out, "layers 2..30"));  // derived from the 40 layers
  EXPECT_TRUE(
      Contains(o.out, "written to " + dir.path("run.analysis.h5") + ", group /analysis/v_z/"));
  h5::ScopedErrorSilence silence;
  const h5::File f = h5::open_file(dir.path("run.analysis.h5"), H5F_ACC_RDONLY);
  EXPECT_EQ(h5::read_string_attribute(f.get(), "kind"), "granwave_analysis");
  EXPECT_EQ(h5::read_int64_attribute(f.get(), "format_version"), 1);
  EXPECT_EQ(h5::read_int64_attribute(f.get(), "complete"), 1);
  EXPECT_EQ(h5::read_string_attribute(f.get(), "run_file"), file);
  EXPECT_EQ(h5::read_string_attribute(f.get(), "input"), read_run_file(file).input_toml);
  const h5::Group g = h5::open_group(f.get(), "analysis/v_z/latest");
  for (const char* name : {"tof", "dispersion", "frequency_space", "srt", "stiffness"})
    EXPECT_TRUE(h5::has_link(g.get(), name)) << name;
  const h5::Group d = h5::open_group(g.get(), "dispersion");
  std::vector<hsize_t> dims;
  h5::read_dataset<double>(d.get(), "amplitude", &dims);
  ASSERT_EQ(dims.size(), 2u);
  EXPECT_EQ(dims[1], 40u);  // every layer
  EXPECT_GT(h5::read_double_attribute(d.get(), "omega0"), 0.0);
  const h5::Group tof = h5::open_group(g.get(), "tof");
  EXPECT_EQ(h5::read_int64_attribute(tof.get(), "fit_first_layer"), 2);
  EXPECT_EQ(h5::read_int64_attribute(tof.get(), "fit_last_layer"), 30);
  EXPECT_TRUE(Contains(h5::read_string_attribute(g.get(), "settings"), "fit_layers = [2, 30]"));
  EXPECT_FALSE(fs::exists(dir.path("run.analysis.h5.partial")));
}

TEST(AnalyzeCli, OutNamesTheAnalysisFile) {
  const TempDir dir;
  const std::string file = short_run(dir);
  const Outcome o = run_granwave(dir, analyze(file, {"--out", dir.path("sub/a.h5")}));
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(fs::exists(dir.path("sub/a.h5")));
  EXPECT_FALSE(fs::exists(dir.path("run.analysis.h5")));
}

TEST(AnalyzeCli, JsonHasTheDocumentedKeys) {
  const TempDir dir;
  const std::string file = short_run(dir);
  const Outcome o = run_granwave(dir, analyze(file, {"--json", "-o", "a.h5"}));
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
      "assert d['analysis_file']=='a.h5', d['analysis_file'];"
      "assert d['analysis_group'].startswith('/analysis/v_z/'), d['analysis_group'];"
      "assert d['warnings']==[], d['warnings'];"
      "assert d['tof']['fit_layers']==[2,30], d['tof'];"
      "assert 150 < d['tof']['speed_peak'] < 260, d['tof']";
  const int status =
      std::system(("python3 -c " + shell_quote(check) + " " + shell_quote(json)).c_str());
  EXPECT_EQ(status, 0) << o.out;
  EXPECT_TRUE(fs::exists(dir.path("a.h5")));
}

TEST(AnalyzeCli, BadAnalysisKeysAreInputErrors) {
  const TempDir dir;
  const std::string file = short_run(dir);
  Outcome o = run_granwave(dir, analyze(file, {"--set", "analysis.srt_layers=[10,50]"}));
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "key 'analysis.srt_layers'"));
  EXPECT_TRUE(Contains(o.err, "outside the bar's 40 layers"));
  o = run_granwave(dir, analyze(file, {"--set", "analysis.fit_layers=[150,160]"}));
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "key 'analysis.fit_layers'"));
  o = run_granwave(dir, analyze(file, {"--set", "analysis.fit_layers=[5,6]"}));
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "key 'analysis.fit_layers': the speed fits need at least 3 layers"));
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
  // None of these left an analysis file behind, whole or partial.
  EXPECT_FALSE(fs::exists(dir.path("run.analysis.h5")));
  EXPECT_FALSE(fs::exists(dir.path("run.analysis.h5.partial")));
}

TEST(AnalyzeCli, UnphysicalSpeedsAreWarnedAbout) {
  // Three layers at the far end in a window that ends as the front gets there: the
  // arrival-time fits come out several times faster than any wave in the bar.
  const TempDir dir;
  const std::string file = short_run(dir);
  const Outcome o = run_granwave(dir, analyze(file, {"--set", "analysis.fit_layers=[36,38]"}));
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.err, "granwave analyze: warning: v_5 = ")) << o;
  EXPECT_TRUE(Contains(o.err, "is not a physical speed")) << o;
  EXPECT_TRUE(Contains(o.err, "the fit layers 36..38 (source layer 1, bar of 40 layers)")) << o;
  EXPECT_TRUE(Contains(o.err, "(set analysis.fit_layers)")) << o;
  // The defaults on the same file give none.
  const Outcome sound = run_granwave(dir, analyze(file));
  ASSERT_EQ(sound.status, 0) << sound;
  EXPECT_FALSE(Contains(sound.err, "warning")) << sound;
}

TEST(AnalyzeCli, ASineFitThatDoesNotHoldIsRefusedNotPrintedAsNaN) {
  // The S branch with k_t/k_n = 2 is no sine (thesis Fig. 4.7): the file is valid, so the
  // analysis succeeds, but omega0 is not reported, and the warning and the summary say why.
  const TempDir dir;
  const std::string out = dir.path("s.h5");
  const std::string input = std::string(GRANWAVE_SOURCE_DIR) + "/inputs/fcc_s_wave.toml";
  ASSERT_EQ(run_granwave(dir, {"run", input, "--out", out, "--set", "packing.layers=40", "--set",
                               "run.duration=2.5e-4", "--set", "contact.kt=2e5", "--set",
                               "contact.mu_s=0.5", "--set", "contact.mu_d=0.5"})
                .status,
            0);
  const Outcome o = run_granwave(dir, analyze(out));
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.err,
                       "granwave analyze: warning: dispersion: omega0, v(k->0) and the "
                       "wavelengths are not reported: the k > 0 ridge is not the sine"))
      << o;
  EXPECT_TRUE(Contains(o.out, "dispersion: omega0 and v(k->0) not reported")) << o;
  const std::size_t line = o.out.find("  dispersion: ");
  ASSERT_NE(line, std::string::npos) << o;
  EXPECT_EQ(o.out.substr(line, o.out.find('\n', line) - line).find("nan"), std::string::npos) << o;
  const Outcome j = run_granwave(dir, analyze(out, {"--json", "-o", "a.h5"}));
  ASSERT_EQ(j.status, 0) << j;
  const std::string json = dir.write("out.json", j.out);
  const std::string check =
      "import json,sys; d=json.load(open(sys.argv[1]))['dispersion'];"
      "assert d['omega0'] is None and d['speed_k0'] is None, d;"
      "assert 'not the sine' in d['omega0_refusal'], d";
  EXPECT_EQ(std::system(("python3 -c " + shell_quote(check) + " " + shell_quote(json)).c_str()), 0)
      << j.out;
}

TEST(AnalyzeCli, TooShortABarIsRefusedNamingTheKeyAndTheLength) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", reference_input());
  const std::string out = dir.path("short.h5");
  ASSERT_EQ(run_granwave(dir, {"run", input, "--out", out, "--set", "packing.layers=6"}).status, 0);
  const Outcome o = run_granwave(dir, analyze(out));
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "key 'analysis.fit_layers': the bar has 6 layers, too short")) << o;
  EXPECT_FALSE(fs::exists(dir.path("short.analysis.h5")));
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
  EXPECT_TRUE(Contains(o.out, "layers 2/6"));  // srt_layers unset: derived
}

// The noise floor (docs/analysis.md): a Da = 2 delta bar relaxed only to E_kin/E_pot < 1e-6
// with over-damping creeps through the whole record, and analyze says so (stderr and
// --json); the same bar relaxed as shipped (FIRE, force residual 1e-7) does not.
TEST(AnalyzeCli, WarnsOfMotionBeforeThePulseCanArrive) {
  const TempDir dir;
  const std::string input = poly_input();
  const std::vector<std::string> short_bar{"--set", "packing.layers=60", "--set",
                                           "run.duration=5e-4"};
  const std::vector<std::string> creeping{
      "--set", "relax.method=\"damped\"", "--set", "relax.gamma_b=0.5",
      "--set", "relax.force_residual=0",  "--set", "relax.ekin_epot_ratio=1e-6"};
  for (const bool at_rest : {true, false}) {
    const std::string out = dir.path(at_rest ? "rest.h5" : "creep.h5");
    std::vector<std::string> args{"run", input, "--out", out};
    args.insert(args.end(), short_bar.begin(), short_bar.end());
    if (!at_rest) args.insert(args.end(), creeping.begin(), creeping.end());
    ASSERT_EQ(run_granwave(dir, args).status, 0);
    const Outcome o = run_granwave(dir, analyze(out, {"--json"}));
    ASSERT_EQ(o.status, 0) << o;
    const char* warning = "noise floor: before the pulse can reach it, layer ";
    EXPECT_EQ(Contains(o.err, warning), !at_rest) << o;
    EXPECT_EQ(Contains(o.out, warning), !at_rest) << o;  // the JSON's warnings
    if (!at_rest) {
      EXPECT_TRUE(Contains(o.err, "% of its peak")) << o;
    }
  }
}

TEST(AnalyzeCli, Help) {
  const TempDir dir;
  const Outcome o = run_granwave(dir, {"analyze", "--help"});
  EXPECT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, "usage: granwave analyze FILE.h5")) << o;
  EXPECT_TRUE(Contains(o.out, "--out")) << o;
  EXPECT_TRUE(Contains(o.out, "FILE.analysis.h5")) << o;
}

}  // namespace
}  // namespace granwave::cli_test
