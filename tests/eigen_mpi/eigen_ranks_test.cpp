// Rank independence of `granwave eigen`: the same packing analysed on the ranks of
// MPI_COMM_WORLD (z-slabs) and on one process gives the same spectrum, counts, DOS and
// dispersion image. Eigenvalues agree to solver precision, not bitwise: the parallel
// factorisation and reductions round differently (the assembled rows themselves are
// bitwise the same, tests/eigen/frozen_network_test.cpp). Run by ctest at 1-4 ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>

#include "eigen_test_support.hpp"
#include "granwave/eigen/eigen_analysis.hpp"
#include "granwave/eigen/petsc_system.hpp"

namespace granwave {
namespace {

using namespace eigen_test;

Input eigen_input(const std::string& method) {
  Input in;
  in.contact.parameters["kn"] = kKn;
  in.eigen.method = method;
  in.eigen.count_checks = 3;
  in.eigen.dos_bins = 40;
  in.eigen.kpm_moments = 64;
  in.eigen.kpm_vectors = 4;
  in.eigen.f_min = 20000.0;
  in.eigen.f_max = 30000.0;
  return in;
}

void expect_close(const std::vector<double>& a, const std::vector<double>& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  double scale = 0.0;
  for (double v : b) scale = std::max(scale, std::abs(v));
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], tol * scale) << i;
}

void check_method(const std::string& method) {
  const Packing packing = periodic_fcc(4, 4, 4);
  const Input input = eigen_input(method);
  const EigenFileRecord world = analyse_modes(input, packing, MPI_COMM_WORLD);
  const EigenFileRecord self = analyse_modes(input, packing, MPI_COMM_SELF);
  EXPECT_EQ(world.n_dofs, 192);
  expect_close(world.eigenvalue, self.eigenvalue, 1e-10);
  expect_close(world.dos_counts, self.dos_counts, 1e-10);
  EXPECT_EQ(world.check_exact_count, self.check_exact_count);
  expect_close(world.check_estimated_count, self.check_estimated_count, 1e-10);
  expect_close(world.kpm_moments, self.kpm_moments, 1e-10);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) {
    expect_close(world.image_longitudinal, self.image_longitudinal, 1e-7);
    expect_close(world.image_transverse, self.image_transverse, 1e-7);
  }
}

TEST(EigenRanks, AllModes) { check_method("all"); }
TEST(EigenRanks, DensityOfStates) { check_method("dos"); }

}  // namespace
}  // namespace granwave

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  int status = 0;
  {
    granwave::PetscSession session;
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    if (rank != 0) delete listeners.Release(listeners.default_result_printer());
    status = RUN_ALL_TESTS();
    MPI_Allreduce(MPI_IN_PLACE, &status, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  }
  return status;
}
