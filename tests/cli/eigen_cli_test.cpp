// `granwave eigen` seen from outside: the JSON keys of the issue, a complete eigen file
// with all modes of a small periodic bar, PETSc options passed through, and bad input
// refused with exit status 2 before any output file exists.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cli/cli_support.hpp"
#include "granwave/io/hdf5_io.hpp"

namespace granwave::cli_test {
namespace {

TEST(EigenCli, JsonSummaryAndCompleteFile) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", periodic_eigen_bar("method = \"all\"\n"));
  const Outcome o =
      run_granwave(dir, {"eigen", input, "--out", "modes.h5", "--json", "-eps_tol", "1e-12"});
  ASSERT_EQ(o.status, 0) << o;
  for (const char* key : {"\"n_dofs\": 192", "\"n_modes\": 192", "\"f_min_hz\"", "\"f_max_hz\"",
                          "\"dos_peaks_hz\": [", "\"wall_seconds\""})
    EXPECT_TRUE(Contains(o.out, key)) << o;
  const h5::ScopedErrorSilence silence;
  const h5::File file = h5::open_file(dir.path("modes.h5"), H5F_ACC_RDONLY);
  EXPECT_EQ(h5::read_int64_attribute(file.get(), "complete"), 1);
  EXPECT_EQ(h5::read_string_attribute(file.get(), "kind"), "granwave_eigen");
  EXPECT_EQ(h5::read_int64_attribute(file.get(), "format_version"), 1);
  const h5::Group eigen = h5::open_group(file.get(), "eigen");
  std::vector<hsize_t> dims;
  const std::vector<double> f = h5::read_dataset<double>(eigen.get(), "frequency", &dims);
  ASSERT_EQ(dims, std::vector<hsize_t>{192});
  // The highest Bloch frequency among the wave vectors the 4x4x4 periodic box allows,
  // sqrt(8 k/m) / 2 pi: 49.18 kHz for k = 1e5 N/m, a = 1 mm, rho = 2000.
  EXPECT_NEAR(f.back(), 49181.96, 0.05);
  // An eigen file is no run file: analyze says so.
  const Outcome analyzed = run_granwave(dir, {"analyze", "modes.h5"});
  EXPECT_EQ(analyzed.status, 2) << analyzed;
  EXPECT_TRUE(Contains(analyzed.err,
                       "modes.h5 is an eigen file (kind granwave_eigen); "
                       "`granwave analyze` reads run files (granwave_run)"))
      << analyzed;
}

// The KPM estimate states its accuracy: the vectors follow from eigen.kpm_count_error
// (ceil(2 / (192 x 0.05^2)) = 5) and the error they reach, sqrt(2 / (5 x 192)), is printed
// and stored with the count checks.
TEST(EigenCli, KernelPolynomialStatesItsAccuracy) {
  const TempDir dir;
  const std::string input =
      dir.write("in.toml",
                periodic_eigen_bar("method = \"dos\"\nkpm_count_error = 0.05\ncount_checks = 2\n"));
  const Outcome o = run_granwave(dir, {"eigen", input, "--out", "dos.h5", "--json"});
  ASSERT_EQ(o.status, 0) << o;
  for (const char* key : {"\"kpm_vectors\": 5", "\"kpm_count_error\": 0.0456", "\"phase_seconds\""})
    EXPECT_TRUE(Contains(o.out, key)) << o;
  const h5::ScopedErrorSilence silence;
  const h5::File file = h5::open_file(dir.path("dos.h5"), H5F_ACC_RDONLY);
  const h5::Group dos = h5::open_group(file.get(), "eigen/dos");
  EXPECT_EQ(h5::read_int64_attribute(dos.get(), "kpm_vectors"), 5);
  EXPECT_NEAR(h5::read_double_attribute(dos.get(), "kpm_count_error"), std::sqrt(2.0 / 960.0),
              1e-15);
  EXPECT_EQ(h5::read_int64_attribute(dos.get(), "count_checks_asked"), 2);
  std::vector<hsize_t> dims;
  h5::read_dataset<double>(dos.get(), "check_exact_count", &dims);
  EXPECT_EQ(dims, std::vector<hsize_t>{2});
}

TEST(EigenCli, BadEigenInputIsRefusedWithoutOutput) {
  const TempDir dir;
  const std::string input = dir.write("in.toml", periodic_eigen_bar("method = \"interval\"\n"));
  const Outcome o = run_granwave(dir, {"eigen", input, "--out", "modes.h5"});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "eigen.f_max")) << o;
  EXPECT_FALSE(fs::exists(dir.path("modes.h5")));
  const Outcome no_out = run_granwave(dir, {"eigen", input});
  EXPECT_EQ(no_out.status, 2) << no_out;
  EXPECT_TRUE(Contains(no_out.err, "--out")) << no_out;
}

TEST(EigenCli, LooseGasWithoutContactsIsRefused) {
  const TempDir dir;
  const std::string input = std::string(GRANWAVE_SOURCE_DIR) + "/inputs/random_loose_gas.toml";
  const Outcome o = run_granwave(dir, {"eigen", input, "--out", "modes.h5"});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err,
                       "key 'packing.type': the packing (packing.type = \"random_loose\") "
                       "has no contacts"))
      << o;
  EXPECT_FALSE(fs::exists(dir.path("modes.h5")));
}

}  // namespace
}  // namespace granwave::cli_test
