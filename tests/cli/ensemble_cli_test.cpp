// `granwave relax` and `granwave ensemble` from the outside: a relaxed packing file that a
// run loads, an ensemble file, and usage errors with exit status 2 and no output.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_support.hpp"
#include "granwave/io/hdf5_io.hpp"

namespace granwave::cli_test {
namespace {

TEST(RelaxCli, SavesAPackingThatARunLoads) {
  const TempDir dir;
  const std::string packing = dir.path("packing.h5");
  const Outcome relaxed =
      run_granwave(dir, {"relax", poly_input(), "--out", packing, "--set", "packing.layers=12"});
  ASSERT_EQ(relaxed.status, 0) << relaxed;
  EXPECT_TRUE(Contains(relaxed.out, "converged after")) << relaxed;
  EXPECT_TRUE(Contains(relaxed.out, "coordination number")) << relaxed;
  EXPECT_TRUE(std::filesystem::exists(packing));
  {
    const h5::ScopedErrorSilence silence;
    const h5::File file = h5::open_file(packing, H5F_ACC_RDONLY);
    EXPECT_EQ(h5::read_string_attribute(file.get(), "kind"), "granwave_packing");
    EXPECT_EQ(h5::read_int64_attribute(file.get(), "format_version"), 1);
  }
  const Outcome analyzed = run_granwave(dir, {"analyze", packing});
  EXPECT_EQ(analyzed.status, 2) << analyzed;
  EXPECT_TRUE(Contains(analyzed.err, "is a packing file (kind granwave_packing)")) << analyzed;
  const Outcome run = run_granwave(
      dir, {"run", poly_input(), "--out", dir.path("run.h5"), "--set", "packing.type=file", "--set",
            "packing.path=" + packing, "--set", "relax.enabled=false", "--set", "run.duration=2e-5",
            "--set", "output.progress=false"});
  EXPECT_EQ(run.status, 0) << run;
  EXPECT_TRUE(claims_complete(dir.path("run.h5")));
}

TEST(RelaxCli, NeedsAnOutputFile) {
  const TempDir dir;
  const Outcome o = run_granwave(dir, {"relax", poly_input()});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "--out")) << o;
}

TEST(EnsembleCli, UsageErrors) {
  const TempDir dir;
  const std::string out = dir.path("e.h5");
  const Outcome no_count = run_granwave(dir, {"ensemble", poly_input(), "--out", out});
  EXPECT_EQ(no_count.status, 2) << no_count;
  EXPECT_TRUE(Contains(no_count.err, "--realizations")) << no_count;
  const Outcome bad_count =
      run_granwave(dir, {"ensemble", poly_input(), "--realizations", "zero", "--out", out});
  EXPECT_EQ(bad_count.status, 2) << bad_count;
  // One process cannot be split into groups of two.
  const Outcome bad_group = run_granwave(dir, {"ensemble", poly_input(), "--realizations", "2",
                                               "--ranks-per-realization", "2", "--out", out});
  EXPECT_EQ(bad_group.status, 2) << bad_group;
  EXPECT_TRUE(Contains(bad_group.err, "does not divide")) << bad_group;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(EnsembleCli, WritesTheEnsembleFile) {
  const TempDir dir;
  const std::string out = dir.path("e.h5");
  const Outcome o =
      run_granwave(dir, {"ensemble", poly_input(), "--realizations", "2", "--out", out, "--field",
                         "sigma_zz", "--set", "packing.layers=12", "--set", "run.duration=5e-5"});
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, "realization 2 of 2")) << o;
  {
    const h5::ScopedErrorSilence silence;
    const h5::File file = h5::open_file(out, H5F_ACC_RDONLY);
    EXPECT_EQ(h5::read_int64_attribute(file.get(), "complete"), 1);
    EXPECT_EQ(h5::read_string_attribute(file.get(), "field"), "sigma_zz");
    EXPECT_EQ(h5::read_string_attribute(file.get(), "kind"), "granwave_ensemble");
    EXPECT_EQ(h5::read_int64_attribute(file.get(), "format_version"), 1);
  }
  const Outcome analyzed = run_granwave(dir, {"analyze", out});
  EXPECT_EQ(analyzed.status, 2) << analyzed;
  EXPECT_TRUE(Contains(analyzed.err,
                       "is an ensemble file (kind granwave_ensemble); "
                       "`granwave analyze` reads run files"))
      << analyzed;
  // The report reads it, with its layer defaults derived from the 12-layer bar.
  const std::string report = std::string(GRANWAVE_SOURCE_DIR) + "/scripts/poly_ensemble_report.py";
  EXPECT_EQ(std::system(("/usr/bin/python3 " + shell_quote(report) + " " + shell_quote(out) + " >" +
                         shell_quote(dir.path("report.txt")) + " 2>&1")
                            .c_str()),
            0)
      << read_text(dir.path("report.txt"));
  EXPECT_TRUE(Contains(read_text(dir.path("report.txt")), "|F| at layer 4 >= 0.1 x layer 2"))
      << read_text(dir.path("report.txt"));
  EXPECT_TRUE(std::filesystem::exists(out + ".parts/realization_00001.h5"));
}

}  // namespace
}  // namespace granwave::cli_test
