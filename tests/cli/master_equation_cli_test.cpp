// `granwave master-equation` from outside: the driver lists and runs it, the file it writes
// is complete, and bad arguments exit 2 without a file.
#include <gtest/gtest.h>

#include "cli/cli_support.hpp"
#include "granwave/io/hdf5_io.hpp"
#include "granwave/io/master_equation_file.hpp"

namespace granwave::cli_test {
namespace {

TEST(CliMasterEquation, TheDriverRunsItAndWritesACompleteFile) {
  const TempDir dir;
  const Outcome help = run_granwave(dir, {"--help"});
  EXPECT_TRUE(Contains(help.out, "master-equation")) << help;
  const std::string out = dir.path("me.h5");
  const Outcome o =
      run_granwave(dir, {"master-equation", "--bands", "100", "--c-hat", "3.4e4", "--modes", "8,10",
                         "--t-max", "5e-3", "--samples", "500", "--out", out});
  ASSERT_EQ(o.status, 0) << o;
  EXPECT_TRUE(Contains(o.out, "wrote " + out));
  const MasterEquationRecord r = read_master_equation_file(out);  // throws unless complete
  EXPECT_EQ(r.q.size(), 500u * 100u);
  const h5::ScopedErrorSilence silence;
  const h5::File file = h5::open_file(out, H5F_ACC_RDONLY);
  EXPECT_EQ(h5::read_int64_attribute(file.get(), "complete"), 1);
}

TEST(CliMasterEquation, BadArgumentsExitTwoAndWriteNothing) {
  const TempDir dir;
  const std::string out = dir.path("me.h5");
  const Outcome o = run_granwave(dir, {"master-equation", "--modes", "8,120", "--out", out});
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "granwave: usage error: --modes: mode 120 is above --bands 100"));
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

}  // namespace
}  // namespace granwave::cli_test
