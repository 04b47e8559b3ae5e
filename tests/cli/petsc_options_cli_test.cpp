// PETSc/SLEPc options on `granwave eigen` are input like any other: a value PETSc cannot
// parse, an unknown solver type and an option nothing reads are refused with exit 2 and
// PETSc's own reason, and no eigen file is left behind (issue 15, case 7).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace granwave::cli_test {
namespace {

Outcome eigen_with(const TempDir& dir, const std::string& method,
                   const std::vector<std::string>& petsc) {
  const std::string input =
      dir.write("in.toml", periodic_eigen_bar("method = \"" + method + "\"\n"));
  std::vector<std::string> args{"eigen", input, "--out", dir.path("modes.h5")};
  args.insert(args.end(), petsc.begin(), petsc.end());
  return run_granwave(dir, args);
}

void expect_refused(const Outcome& o, const TempDir& dir, const std::string& reason) {
  EXPECT_TRUE(o.exited) << o;
  EXPECT_EQ(o.status, 2) << o;
  EXPECT_TRUE(Contains(o.err, "input error")) << o;
  EXPECT_TRUE(Contains(o.err, reason)) << o;
  EXPECT_FALSE(fs::exists(dir.path("modes.h5"))) << o;
}

TEST(PetscOptionsCli, ValueThatDoesNotParse) {
  const TempDir dir;
  expect_refused(eigen_with(dir, "all", {"-eps_tol", "banana"}), dir, "banana");
}

TEST(PetscOptionsCli, UnknownSolverType) {
  const TempDir dir;
  expect_refused(eigen_with(dir, "all", {"-st_ksp_type", "nonsense"}), dir, "nonsense");
}

TEST(PetscOptionsCli, MisspeltOptionIsNotSilentlyIgnored) {
  const TempDir dir;
  expect_refused(eigen_with(dir, "all", {"-eps_tool", "1e-10"}), dir, "-eps_tool");
}

TEST(PetscOptionsCli, SolverOptionWithoutASolver) {
  const TempDir dir;
  expect_refused(eigen_with(dir, "dos", {"-eps_tol", "banana"}), dir, "-eps_tol");
}

TEST(PetscOptionsCli, UsedOptionIsAccepted) {
  const TempDir dir;
  const Outcome o = eigen_with(dir, "all", {"-eps_tol", "1e-10"});
  EXPECT_EQ(o.status, 0) << o;
  EXPECT_TRUE(fs::exists(dir.path("modes.h5"))) << o;
}

}  // namespace
}  // namespace granwave::cli_test
