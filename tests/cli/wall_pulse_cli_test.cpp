// `granwave analyze` of a wall sound test (source.type = "wall_cosine"): the speeds and the
// damping ratio from the two walls' stresses as --json and in /analysis/wall_pulse, on the
// FCC bar between walls (inputs/fcc_wall_pulse.toml, 60 layers for speed).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "cli/cli_support.hpp"

namespace granwave::cli_test {
namespace {

TEST(CliWallPulse, AnalyzeReportsTheWallsSpeedsAndRatio) {
  const TempDir dir;
  const std::string input = std::string(GRANWAVE_SOURCE_DIR) + "/inputs/fcc_wall_pulse.toml";
  const std::string run = dir.path("pulse.h5");
  const Outcome r = run_granwave(dir, {"run", input, "--out", run, "--set", "packing.layers=60",
                                       "--set", "run.duration=9e-4"});
  ASSERT_EQ(r.status, 0) << r;
  const Outcome a = run_granwave(dir, {"analyze", run, "--json", "-o", dir.path("a.h5")});
  ASSERT_EQ(a.status, 0) << a;
  const std::string json = dir.write("out.json", a.out);
  // V_pz = 218.51 m/s (validation.md); the fixed receiver doubles the incident stress.
  const std::string check =
      "import json,sys,h5py; d=json.load(open(sys.argv[1]))['wall_pulse'];"
      "assert d['source_wall']=='z_lower' and d['receiver_wall']=='z_upper', d;"
      "assert all(abs(d[k]-218.51)<0.03*218.51 for k in ('v_5','v_10','v_m','v_0')), d;"
      "assert abs(d['damping_ratio']-0.5)<0.05, d;"
      "g=h5py.File(sys.argv[2])['analysis/wall_pulse'];"
      "assert g.attrs['v_m']==d['v_m'] and g['source_power'].shape==g['frequency'].shape";
  EXPECT_EQ(std::system(("/usr/bin/python3 -c " + shell_quote(check) + " " + shell_quote(json) +
                         " " + shell_quote(dir.path("a.h5")))
                            .c_str()),
            0)
      << a.out;
}

}  // namespace
}  // namespace granwave::cli_test
