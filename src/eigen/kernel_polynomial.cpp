// Kernel polynomial method (Weisse et al., Rev. Mod. Phys. 78, 275 (2006)) for the density
// of states of M^-1/2 K M^-1/2: stochastic traces of Chebyshev polynomials, then a
// Jackson-damped series whose integral is the eigenvalue count.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "granwave/eigen/spectrum.hpp"

namespace granwave {

namespace {

// A random sign from the (seed, vector, global DOF) triple: the same vector on any
// decomposition.
double random_sign(std::uint64_t seed, std::uint64_t vector, std::uint64_t dof) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + vector * 0xBF58476D1CE4E5B9ULL + dof;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return (z >> 63) ? 1.0 : -1.0;
}

double dot(Vec a, Vec b) {
  PetscScalar value = 0.0;
  petsc_check(VecDot(a, b, &value), "VecDot");
  return value;
}

// <t, t> and <t, u> in one pass over t and one reduction. (PETSc's VecMDot goes through
// BLAS dgemv, which with Debian's reference BLAS took two thirds of the moments' time.)
std::array<double, 2> products_with(Vec t, Vec u, MPI_Comm comm) {
  const double *a = nullptr, *b = nullptr;
  PetscInt n = 0;
  petsc_check(VecGetLocalSize(t, &n), "VecGetLocalSize");
  petsc_check(VecGetArrayRead(t, &a), "VecGetArrayRead");
  petsc_check(VecGetArrayRead(u, &b), "VecGetArrayRead");
  std::array<double, 2> sums{0.0, 0.0};
  for (PetscInt i = 0; i < n; ++i) {
    sums[0] += a[i] * a[i];
    sums[1] += a[i] * b[i];
  }
  petsc_check(VecRestoreArrayRead(t, &a), "VecRestoreArrayRead");
  petsc_check(VecRestoreArrayRead(u, &b), "VecRestoreArrayRead");
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), 2, MPI_DOUBLE, MPI_SUM, comm);
  return sums;
}

}  // namespace

ChebyshevMoments kpm_moments(const DistributedSystem& system, int moments, int vectors,
                             std::uint64_t seed) {
  ChebyshevMoments out;
  out.n_dofs = system.n_dofs();
  // [0, bound] with a small margin, so that rounding never leaves [-1, 1].
  const double bound = system.eigenvalue_bound() * 1.01;
  out.centre = 0.5 * bound;
  out.half_width = 0.5 * bound * 1.02;
  out.mu.assign(moments, 0.0);

  // A~ = (D K D - centre) / half_width with D = M^-1/2.
  Mat a = nullptr;
  petsc_check(MatDuplicate(system.stiffness(), MAT_COPY_VALUES, &a), "MatDuplicate");
  Vec scale = nullptr;
  petsc_check(VecDuplicate(system.mass_diagonal(), &scale), "VecDuplicate");
  petsc_check(VecCopy(system.mass_diagonal(), scale), "VecCopy");
  petsc_check(VecSqrtAbs(scale), "VecSqrtAbs");
  petsc_check(VecReciprocal(scale), "VecReciprocal");
  petsc_check(MatDiagonalScale(a, scale, scale), "MatDiagonalScale");
  petsc_check(MatShift(a, -out.centre), "MatShift");
  petsc_check(MatScale(a, 1.0 / out.half_width), "MatScale");

  Vec t_prev = nullptr, t_now = nullptr, t_next = nullptr;
  petsc_check(MatCreateVecs(a, &t_prev, nullptr), "MatCreateVecs");
  petsc_check(VecDuplicate(t_prev, &t_now), "VecDuplicate");
  petsc_check(VecDuplicate(t_prev, &t_next), "VecDuplicate");
  const int half = (moments + 1) / 2;
  for (int r = 0; r < vectors; ++r) {
    double* v = nullptr;
    petsc_check(VecGetArray(t_prev, &v), "VecGetArray");
    for (PetscInt i = 0; i < system.local_dofs(); ++i)
      v[i] = random_sign(seed, static_cast<std::uint64_t>(r),
                         static_cast<std::uint64_t>(system.first_dof() + i));
    petsc_check(VecRestoreArray(t_prev, &v), "VecRestoreArray");
    petsc_check(MatMult(a, t_prev, t_now), "MatMult");
    const double mu0 = dot(t_prev, t_prev), mu1 = dot(t_now, t_prev);
    // Doubling: with t_k = T_k(A~) v, <v, T_2k v> = 2<t_k, t_k> - mu0 and
    // <v, T_2k+1 v> = 2<t_k+1, t_k> - mu1, so n moments cost n/2 products.
    auto add = [&](int n, double value) {
      if (n < moments) out.mu[n] += value;
    };
    add(0, mu0);
    add(1, mu1);
    for (int k = 1; k < half; ++k) {
      petsc_check(MatMult(a, t_now, t_next), "MatMult");
      petsc_check(VecAXPBY(t_next, -1.0, 2.0, t_prev), "VecAXPBY");  // 2 A t_k - t_k-1
      const std::array<double, 2> products = products_with(t_now, t_next, system.comm());
      add(2 * k, 2.0 * products[0] - mu0);
      add(2 * k + 1, 2.0 * products[1] - mu1);
      std::swap(t_prev, t_now);
      std::swap(t_now, t_next);
    }
  }
  for (double& m : out.mu) m /= static_cast<double>(vectors) * static_cast<double>(out.n_dofs);
  VecDestroy(&t_prev);
  VecDestroy(&t_now);
  VecDestroy(&t_next);
  VecDestroy(&scale);
  MatDestroy(&a);
  return out;
}

int kpm_vectors_for(std::int64_t n_dofs, double count_error) {
  const double needed = 2.0 / (static_cast<double>(n_dofs) * count_error * count_error);
  return std::max(1, static_cast<int>(std::ceil(needed)));
}

double kpm_count_error_of(std::int64_t n_dofs, int vectors) {
  return std::sqrt(2.0 / (static_cast<double>(vectors) * static_cast<double>(n_dofs)));
}

double kpm_count_below(const ChebyshevMoments& m, double lambda) {
  const double x = (lambda - m.centre) / m.half_width;
  if (x <= -1.0) return 0.0;
  if (x >= 1.0) return static_cast<double>(m.n_dofs);
  const double theta = std::acos(x);
  const int n_moments = static_cast<int>(m.mu.size());
  const double pi = std::numbers::pi;
  const double q = pi / (n_moments + 1);
  // Integral over [-1, x] of T_n(t) / (pi sqrt(1 - t^2)): (pi - theta)/pi for n = 0 and
  // -sin(n theta) / (n pi) otherwise; the Jackson kernel g_n damps Gibbs oscillations.
  double count = m.mu.empty() ? 0.0 : m.mu[0] * (pi - theta) / pi;
  for (int n = 1; n < n_moments; ++n) {
    const double jackson =
        ((n_moments - n + 1) * std::cos(q * n) + std::sin(q * n) / std::tan(q)) / (n_moments + 1);
    count -= 2.0 * jackson * m.mu[n] * std::sin(n * theta) / (n * pi);
  }
  return count * static_cast<double>(m.n_dofs);
}

}  // namespace granwave
