#pragma once
// The three ways to the spectrum of K x = omega^2 M x (docs/file-format.md /eigen):
// every eigenpair in an interval by spectrum slicing (Krylov-Schur with shift-and-invert
// and MUMPS Cholesky inertia; "all modes" is the interval up to the Gershgorin bound),
// exact eigenvalue counts below a shift (Sylvester inertia of K - sigma M), and the
// kernel polynomial estimate of the density of states (matrix-vector products only).
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "granwave/eigen/petsc_system.hpp"

namespace granwave {

// Called for every eigenpair in increasing eigenvalue order; `vector` (M-normalised,
// global DOF order) is complete on rank 0 only and empty when vectors were not asked for.
using ModeVisitor = std::function<void(double eigenvalue, std::span<const double> vector)>;

// Eigenvalues omega^2 in (lo, hi]; lo may be negative so that zero modes (free or fully
// periodic packings) are included. Collective. Options -eps_*, -st_*, -mat_mumps_* apply.
// Needs MatrixStorage::scalar (SLEPc forms K - sigma M from two matrices of one type).
std::vector<double> eigenpairs_in_interval(const DistributedSystem& system, double lo, double hi,
                                           bool want_vectors, const ModeVisitor& visit);

// Number of eigenvalues below `sigma` (exact, from the inertia of K - sigma M). Collective.
std::int64_t count_eigenvalues_below(const DistributedSystem& system, double sigma);

// Chebyshev moments mu_n = tr T_n(A~) / n_dofs estimated with `vectors` random sign
// vectors (seeded per global DOF, so the same on any number of ranks and in either
// MatrixStorage up to rounding),
// A~ = (M^-1/2 K M^-1/2 - centre) / half_width mapping [0, bound] into [-1, 1].
struct ChebyshevMoments {
  double centre = 0.0, half_width = 1.0;
  std::int64_t n_dofs = 0;
  std::vector<double> mu;
};
ChebyshevMoments kpm_moments(const DistributedSystem& system, int moments, int vectors,
                             std::uint64_t seed);

// The stochastic error of the count below any frequency, as a fraction of n_dofs: with
// R sign vectors the count's variance is 2 (||P||_F^2 - sum P_ii^2) / R <= 2 tr P / R for
// the spectral projector P, so its standard deviation is at most sqrt(2 / (R n_dofs)) of
// n_dofs. kpm_vectors_for gives the fewest vectors that reach `count_error`,
// kpm_count_error_of the bound that `vectors` reach. (The Jackson kernel's smoothing is
// an error of its own, set by the number of moments.)
int kpm_vectors_for(std::int64_t n_dofs, double count_error);
double kpm_count_error_of(std::int64_t n_dofs, int vectors);

// Kernel-polynomial (Jackson-damped) estimate of the number of eigenvalues below lambda.
double kpm_count_below(const ChebyshevMoments& moments, double lambda);

}  // namespace granwave
