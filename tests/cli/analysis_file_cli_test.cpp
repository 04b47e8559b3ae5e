// The analysis file from outside (issue 19, acceptance 4): analyze only reads the run file
// (byte-identical afterwards, also while h5py holds it open and when it is read-only),
// keeps the analyses of other fields and settings, refuses to write into the run file or
// over a file of another kind, refuses files of other kinds, and works with its defaults
// on a 40-layer bar.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_support.hpp"
#include "granwave/io/hdf5_io.hpp"

namespace granwave::cli_test {
namespace {

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string forty_layer_run(const TempDir& dir, const std::string& duration = "2.5e-4") {
  const std::string input = dir.write("in.toml", reference_input());
  const std::string out = dir.path("run.h5");
  const Outcome o = run_granwave(dir, {"run", input, "--out", out, "--set", "packing.layers=40",
                                       "--set", "run.duration=" + duration});
  EXPECT_EQ(o.status, 0) << o;
  return out;
}

// The names under /analysis/<field> of the analysis file (tags and `latest`).
std::vector<std::string> tags(const std::string& analysis_file, const std::string& field) {
  const h5::ScopedErrorSilence silence;
  const h5::File f = h5::open_file(analysis_file, H5F_ACC_RDONLY);
  const h5::Group g = h5::open_group(f.get(), "analysis/" + field);
  return h5::link_names(g.get());
}

TEST(AnalysisFileCli, TheRunFileStaysByteIdentical) {
  const TempDir dir;
  const std::string run = forty_layer_run(dir);
  const std::string analysis = dir.path("run.analysis.h5");
  ::chmod(run.c_str(), 0444);  // archived read-only (root may still write: the bytes tell)
  const std::string before = bytes_of(run);
  ASSERT_GT(before.size(), 1000u);
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, {"--field", "u_z"}, {}, {"--set", "analysis.phi=2"}}) {
    std::vector<std::string> args{"analyze", run};
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome o = run_granwave(dir, args);
    ASSERT_EQ(o.status, 0) << o;
    EXPECT_EQ(bytes_of(run), before) << "after analyze with " << extra.size() << " extra words";
  }
  // Both fields present; v_z with the default settings (analysed twice: replaced) and phi 2.
  EXPECT_EQ(tags(analysis, "u_z").size(), 2u);  // one tag and latest
  EXPECT_EQ(tags(analysis, "v_z").size(), 3u);  // two tags and latest
  const h5::ScopedErrorSilence silence;
  const h5::File f = h5::open_file(analysis, H5F_ACC_RDONLY);
  const h5::Group latest = h5::open_group(f.get(), "analysis/v_z/latest/dispersion");
  EXPECT_EQ(h5::read_double_attribute(latest.get(), "phi"), 2.0);
  const h5::File r = h5::open_file(run, H5F_ACC_RDONLY);
  EXPECT_FALSE(h5::has_link(r.get(), "analysis"));
}

TEST(AnalysisFileCli, WorksWhileH5pyHoldsTheRunFileOpen) {
  const TempDir dir;
  const std::string run = forty_layer_run(dir);
  const std::string ready = dir.path("reader.ready"), pid = dir.path("reader.pid");
  // A notebook's h5py.File(run) (mode "r"), held open for the whole analysis.
  const std::string reader =
      "import h5py,sys,time; f=h5py.File(sys.argv[1],'r'); f['signals/time'][:];"
      "open(sys.argv[2],'w').close(); time.sleep(60)";
  ASSERT_EQ(std::system(("/usr/bin/python3 -c " + shell_quote(reader) + " " + shell_quote(run) +
                         " " + shell_quote(ready) + " </dev/null >/dev/null 2>&1 & echo $! >" +
                         shell_quote(pid))
                            .c_str()),
            0);
  for (int i = 0; i < 300 && !fs::exists(ready); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(fs::exists(ready)) << "the h5py reader did not start";
  const Outcome o = run_granwave(dir, {"analyze", run});
  ::kill(std::stoi(read_text(pid)), SIGTERM);
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(fs::exists(dir.path("run.analysis.h5")));
}

TEST(AnalysisFileCli, OutIsNeverTheRunFile) {
  const TempDir dir;
  const std::string run = forty_layer_run(dir);
  const std::string before = bytes_of(run);
  fs::create_symlink(run, dir.path("link.h5"));
  fs::create_hard_link(run, dir.path("hard.h5"));
  for (const std::string& out : {run, std::string("run.h5"), std::string("./run.h5"),
                                 dir.path("link.h5"), dir.path("hard.h5")}) {
    const Outcome o = run_granwave(dir, {"analyze", run, "--out", out});
    EXPECT_EQ(o.status, 2) << out << "\n" << o;
    EXPECT_TRUE(Contains(o.err, "is the run file itself; analyze never writes into the run file"))
        << o;
  }
  EXPECT_EQ(bytes_of(run), before);
}

TEST(AnalysisFileCli, FilesOfOtherKindsAreRefusedPlainly) {
  const TempDir dir;
  const std::string run = forty_layer_run(dir);
  const std::string lattice = dir.path("lattice.h5");
  ASSERT_EQ(run_granwave(dir, {"lattice", dir.path("in.toml"), "--out", lattice}).status, 0);
  {
    const h5::ScopedErrorSilence silence;
    const h5::File f = h5::open_file(lattice, H5F_ACC_RDONLY);
    EXPECT_EQ(h5::read_string_attribute(f.get(), "kind"), "granwave_lattice");
    EXPECT_EQ(h5::read_int64_attribute(f.get(), "format_version"), 1);
  }
  Outcome o = run_granwave(dir, {"analyze", lattice});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "granwave: input error: " + lattice +
                                  " is a lattice file (kind granwave_lattice); `granwave "
                                  "analyze` reads run files (granwave_run)"))
      << o;
  // Its own output is no run file either; nor is an analysis file a place for a lattice.
  ASSERT_EQ(run_granwave(dir, {"analyze", run}).status, 0);
  o = run_granwave(dir, {"analyze", dir.path("run.analysis.h5")});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "is an analysis file (kind granwave_analysis)")) << o;
  const std::string lattice_bytes = bytes_of(lattice);
  o = run_granwave(dir, {"analyze", run, "--out", lattice});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err,
                       "is a lattice file (kind granwave_lattice); `granwave analyze` "
                       "adds to analysis files"))
      << o;
  EXPECT_EQ(bytes_of(lattice), lattice_bytes);
  // Not HDF5 at all.
  o = run_granwave(dir, {"analyze", dir.path("in.toml")});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "in.toml is not an HDF5 file")) << o;
  // --resume continues run files only.
  o = run_granwave(dir, {"run", dir.path("in.toml"), "--out", lattice, "--resume"});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err,
                       "is a lattice file (kind granwave_lattice); `granwave run "
                       "--resume` reads run files (granwave_run)"))
      << o;
  EXPECT_EQ(bytes_of(lattice), lattice_bytes);
}

TEST(AnalysisFileCli, RunFilesOfOlderBuildsAreStillRead) {
  // No root kind, and the /analysis group older builds wrote into the run file: ignored.
  const TempDir dir;
  const std::string run = forty_layer_run(dir);
  const std::string strip =
      "import h5py,sys; f=h5py.File(sys.argv[1],'a'); del f.attrs['kind'];"
      "del f.attrs['format_version']; f.create_group('analysis/tof').attrs['speed_peak']=1.0";
  ASSERT_EQ(
      std::system(("/usr/bin/python3 -c " + shell_quote(strip) + " " + shell_quote(run)).c_str()),
      0);
  const Outcome o = run_granwave(dir, {"analyze", run, "--json"});
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, "\"speed_peak\": 21")) << o;  // ~218 m/s, not the stale 1.0
}

TEST(AnalysisFileCli, FortyLayerPWaveWithTheDefaults) {
  // inputs/fcc_p_wave.toml cut to 40 layers. The 200-layer values (docs/validation.md):
  // v_m 218.17 m/s over layers 10..150, v(k->0) 218.38, v_p(low) 217.11, V_pz 218.40.
  // On 40 layers v_m, v(k->0) and v_p(low) stay within 2 % of V_pz; the 5 % and 10 %
  // arrivals, whose fronts have had only 30 layers to spread, come out about 8 % faster
  // (v_5 225 m/s on 200 layers).
  const TempDir dir;
  const std::string run = dir.path("p40.h5");
  const std::string input = std::string(GRANWAVE_SOURCE_DIR) + "/inputs/fcc_p_wave.toml";
  ASSERT_EQ(run_granwave(dir, {"run", input, "--out", run, "--set", "packing.layers=40", "--set",
                               "run.duration=4e-4", "--set", "output.progress=false"})
                .status,
            0);
  const Outcome o = run_granwave(dir, {"analyze", run, "--json"});
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_FALSE(Contains(o.err, "warning")) << o;
  const std::string json = dir.write("p40.json", o.out);
  const std::string check =
      "import json,sys; d=json.load(open(sys.argv[1])); t=d['tof']; v=d['stiffness']['vp_z'];"
      "assert t['fit_layers']==[2,30] and d['srt']['layers']==[2,6], d;"
      "assert abs(v-218.40)<0.1, v;"
      "assert abs(t['speed_peak']/v-1)<0.02, t;"
      "assert abs(d['dispersion']['speed_k0']/v-1)<0.01, d['dispersion'];"
      "assert abs(d['srt']['vp_low']/v-1)<0.03, d['srt'];"
      "assert all(0.95<t[k]/v<1.15 for k in ('speed_5','speed_10','speed_zero')), t";
  EXPECT_EQ(
      std::system(("/usr/bin/python3 -c " + shell_quote(check) + " " + shell_quote(json)).c_str()),
      0)
      << o.out;
}

}  // namespace
}  // namespace granwave::cli_test
