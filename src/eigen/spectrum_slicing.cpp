#include <slepceps.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "granwave/eigen/spectrum.hpp"

namespace granwave {

namespace {

// Shift-and-invert with a MUMPS Cholesky factorisation: the factor's inertia is what
// spectrum slicing counts with. In parallel MUMPS gives the inertia only without its
// ScaLAPACK root (ICNTL(13) = 1); ICNTL(24) detects the null pivots of zero modes.
void use_mumps_cholesky(KSP ksp) {
  // The factor takes its options with the spectral transformation's prefix "st_".
  set_default_option("-st_mat_mumps_icntl_13", "1");
  set_default_option("-st_mat_mumps_icntl_24", "1");
  petsc_check(KSPSetType(ksp, KSPPREONLY), "KSPSetType");
  PC pc = nullptr;
  petsc_check(KSPGetPC(ksp, &pc), "KSPGetPC");
  petsc_check(PCSetType(pc, PCCHOLESKY), "PCSetType");
  petsc_check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), "PCFactorSetMatSolverType");
}

struct EpsDeleter {
  void operator()(EPS eps) const { EPSDestroy(&eps); }
};

}  // namespace

std::vector<double> eigenpairs_in_interval(const DistributedSystem& system, double lo, double hi,
                                           bool want_vectors, const ModeVisitor& visit) {
  if (system.storage() != MatrixStorage::scalar)
    throw std::logic_error("eigenpairs_in_interval: spectrum slicing needs the scalar storage");
  EPS raw = nullptr;
  petsc_check(EPSCreate(system.comm(), &raw), "EPSCreate");
  std::unique_ptr<_p_EPS, EpsDeleter> eps(raw);
  petsc_check(EPSSetOperators(raw, system.stiffness(), system.mass()), "EPSSetOperators");
  petsc_check(EPSSetProblemType(raw, EPS_GHEP), "EPSSetProblemType");
  petsc_check(EPSSetType(raw, EPSKRYLOVSCHUR), "EPSSetType");
  petsc_check(EPSSetWhichEigenpairs(raw, EPS_ALL), "EPSSetWhichEigenpairs");
  petsc_check(EPSSetInterval(raw, lo, hi), "EPSSetInterval");
  // Residual 1e-9 gives eigenvalues to about 1e-12 of the largest (errors go as the
  // residual squared): the closed-form tests ask for 1e-8.
  petsc_check(EPSSetTolerances(raw, 1e-9, PETSC_DEFAULT), "EPSSetTolerances");
  // Eigenpairs per shift: the orthogonalisation costs about 4 n_modes n_dofs nev flops
  // over the whole interval, while a shift of a bar costs one cheap factorisation. On the
  // 4x4x50 bar (2400 modes) nev = 32 took 16 s of CPU, 16 took 23 s and 128 took 29 s.
  const PetscInt nev = std::min<PetscInt>(system.n_dofs(), 32);
  petsc_check(EPSKrylovSchurSetDimensions(raw, nev, PETSC_DEFAULT, PETSC_DEFAULT),
              "EPSKrylovSchurSetDimensions");
  ST st = nullptr;
  petsc_check(EPSGetST(raw, &st), "EPSGetST");
  petsc_check(STSetType(st, STSINVERT), "STSetType");
  KSP ksp = nullptr;
  petsc_check(STGetKSP(st, &ksp), "STGetKSP");
  use_mumps_cholesky(ksp);
  if (const PetscErrorCode code = EPSSetFromOptions(raw); code != 0) {
    // A bad value in the PETSc options leaves the solver half-configured, and destroying
    // it then crashes: it is left to the end of the process instead.
    eps.release();
    throw_petsc_option_error(code);
  }
  petsc_check(EPSSolve(raw), "EPSSolve");

  PetscInt converged = 0;
  petsc_check(EPSGetConverged(raw, &converged), "EPSGetConverged");
  Vec x = nullptr, x_root = nullptr;
  VecScatter to_root = nullptr;
  if (want_vectors) {
    petsc_check(MatCreateVecs(system.stiffness(), &x, nullptr), "MatCreateVecs");
    petsc_check(VecScatterCreateToZero(x, &to_root, &x_root), "VecScatterCreateToZero");
  }
  std::vector<double> values;
  values.reserve(converged);
  for (PetscInt i = 0; i < converged; ++i) {
    PetscScalar value = 0.0;
    petsc_check(EPSGetEigenpair(raw, i, &value, nullptr, x, nullptr), "EPSGetEigenpair");
    values.push_back(value);
    std::span<const double> vector;
    const PetscScalar* data = nullptr;
    if (want_vectors) {
      petsc_check(VecScatterBegin(to_root, x, x_root, INSERT_VALUES, SCATTER_FORWARD), "scatter");
      petsc_check(VecScatterEnd(to_root, x, x_root, INSERT_VALUES, SCATTER_FORWARD), "scatter");
      PetscInt length = 0;
      petsc_check(VecGetLocalSize(x_root, &length), "VecGetLocalSize");
      petsc_check(VecGetArrayRead(x_root, &data), "VecGetArrayRead");
      vector = {data, static_cast<std::size_t>(length)};
    }
    if (visit) visit(value, vector);
    if (data) petsc_check(VecRestoreArrayRead(x_root, &data), "VecRestoreArrayRead");
  }
  VecScatterDestroy(&to_root);
  VecDestroy(&x_root);
  VecDestroy(&x);
  return values;
}

std::int64_t count_eigenvalues_below(const DistributedSystem& system, double sigma) {
  set_default_option("-mat_mumps_icntl_13", "1");
  set_default_option("-mat_mumps_icntl_24", "1");
  Mat shifted = nullptr, factor = nullptr;
  petsc_check(MatDuplicate(system.stiffness(), MAT_COPY_VALUES, &shifted), "MatDuplicate");
  // M is diagonal: K - sigma M changes the diagonal only, the same sums in either storage.
  Vec minus_sigma_m = nullptr;
  petsc_check(VecDuplicate(system.mass_diagonal(), &minus_sigma_m), "VecDuplicate");
  petsc_check(VecCopy(system.mass_diagonal(), minus_sigma_m), "VecCopy");
  petsc_check(VecScale(minus_sigma_m, -sigma), "VecScale");
  petsc_check(MatDiagonalSet(shifted, minus_sigma_m, ADD_VALUES), "MatDiagonalSet");
  VecDestroy(&minus_sigma_m);
  petsc_check(MatSetOption(shifted, MAT_SYMMETRIC, PETSC_TRUE), "MatSetOption");
  petsc_check(MatGetFactor(shifted, MATSOLVERMUMPS, MAT_FACTOR_CHOLESKY, &factor), "MatGetFactor");
  MatFactorInfo info;
  petsc_check(MatFactorInfoInitialize(&info), "MatFactorInfoInitialize");
  petsc_check(MatCholeskyFactorSymbolic(factor, shifted, nullptr, &info), "Cholesky (symbolic)");
  petsc_check(MatCholeskyFactorNumeric(factor, shifted, &info), "Cholesky (numeric)");
  PetscInt negative = 0, zero = 0, positive = 0;
  petsc_check(MatGetInertia(factor, &negative, &zero, &positive), "MatGetInertia");
  MatDestroy(&factor);
  MatDestroy(&shifted);
  return negative;
}

}  // namespace granwave
