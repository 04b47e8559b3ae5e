#include "granwave/eigen/petsc_system.hpp"

#include <slepcsys.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace granwave {

void petsc_check(PetscErrorCode code, const char* what) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw std::runtime_error(std::string("PETSc/SLEPc: ") + what +
                           " failed: " + (text ? text : "unknown error") + " (code " +
                           std::to_string(code) + ")");
}

PetscSession::PetscSession(const std::vector<std::string>& options) {
  petsc_check(SlepcInitialize(nullptr, nullptr, nullptr, nullptr), "SlepcInitialize");
  // Errors come back as codes that petsc_check turns into exceptions, with one message.
  if (!std::getenv("GRANWAVE_PETSC_TRACEBACK"))
    petsc_check(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr), "PetscPushErrorHandler");
  std::string text;
  for (const std::string& o : options) text += (text.empty() ? "" : " ") + o;
  if (!text.empty()) petsc_check(PetscOptionsInsertString(nullptr, text.c_str()), "options");
}

PetscSession::~PetscSession() {
  if (!std::getenv("GRANWAVE_PETSC_TRACEBACK")) PetscPopErrorHandler();
  SlepcFinalize();
}

void set_default_option(const char* name, const char* value) {
  PetscBool given = PETSC_FALSE;
  petsc_check(PetscOptionsHasName(nullptr, nullptr, name, &given), "PetscOptionsHasName");
  if (!given) petsc_check(PetscOptionsSetValue(nullptr, name, value), "PetscOptionsSetValue");
}

DistributedSystem::DistributedSystem(const FrozenNetwork& net, BlockRange range, MPI_Comm comm)
    : comm_(comm), bs_(net.model.block_size()) {
  n_ = static_cast<PetscInt>(net.n_dofs());
  first_ = static_cast<PetscInt>(range.first * bs_);
  local_ = static_cast<PetscInt>((range.end - range.first) * bs_);
  const BlockRows rows = stiffness_rows(net, range.first, range.end);

  // Exact preallocation: blocks inside / outside this rank's diagonal block of rows.
  std::vector<PetscInt> diagonal_nnz(local_), off_nnz(local_);
  for (std::int64_t r = 0; r < rows.rows(); ++r) {
    PetscInt inside = 0, outside = 0;
    for (std::int64_t e = rows.offset[r]; e < rows.offset[r + 1]; ++e)
      (rows.column[e] >= range.first && rows.column[e] < range.end ? inside : outside) += bs_;
    for (int a = 0; a < bs_; ++a) {
      diagonal_nnz[r * bs_ + a] = inside;
      off_nnz[r * bs_ + a] = outside;
    }
  }
  petsc_check(MatCreate(comm, &k_), "MatCreate");
  petsc_check(MatSetSizes(k_, local_, local_, n_, n_), "MatSetSizes");
  petsc_check(MatSetType(k_, MATAIJ), "MatSetType");
  petsc_check(MatSetBlockSize(k_, bs_), "MatSetBlockSize");
  petsc_check(MatSeqAIJSetPreallocation(k_, 0, diagonal_nnz.data()), "preallocation");
  petsc_check(MatMPIAIJSetPreallocation(k_, 0, diagonal_nnz.data(), 0, off_nnz.data()),
              "preallocation");
  petsc_check(MatSetOption(k_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE), "MatSetOption");

  const std::vector<double> mass = granwave::mass_diagonal(net);
  double bound = 0.0;
  for (std::int64_t r = 0; r < rows.rows(); ++r) {
    const PetscInt row = static_cast<PetscInt>(range.first + r);
    std::vector<double> disc(bs_, 0.0);
    for (std::int64_t e = rows.offset[r]; e < rows.offset[r + 1]; ++e) {
      const PetscInt column = static_cast<PetscInt>(rows.column[e]);
      const double* block = rows.values.data() + e * bs_ * bs_;
      petsc_check(MatSetValuesBlocked(k_, 1, &row, 1, &column, block, INSERT_VALUES),
                  "MatSetValuesBlocked");
      for (int a = 0; a < bs_; ++a)
        for (int b = 0; b < bs_; ++b)
          disc[a] += std::abs(block[a * bs_ + b]) /
                     std::sqrt(mass[row * bs_ + a] * mass[column * bs_ + b]);
    }
    for (double d : disc) bound = std::max(bound, d);
  }
  petsc_check(MatAssemblyBegin(k_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  petsc_check(MatAssemblyEnd(k_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  petsc_check(MatSetOption(k_, MAT_SYMMETRIC, PETSC_TRUE), "MatSetOption");
  MPI_Allreduce(&bound, &bound_, 1, MPI_DOUBLE, MPI_MAX, comm);

  petsc_check(MatCreateVecs(k_, &m_diag_, nullptr), "MatCreateVecs");
  double* m = nullptr;
  petsc_check(VecGetArray(m_diag_, &m), "VecGetArray");
  for (PetscInt i = 0; i < local_; ++i) m[i] = mass[first_ + i];
  petsc_check(VecRestoreArray(m_diag_, &m), "VecRestoreArray");
  // M as a matrix for SLEPc's generalized problem (and K - sigma M for the inertia).
  petsc_check(MatCreate(comm, &m_), "MatCreate");
  petsc_check(MatSetSizes(m_, local_, local_, n_, n_), "MatSetSizes");
  petsc_check(MatSetType(m_, MATAIJ), "MatSetType");
  petsc_check(MatSetBlockSize(m_, bs_), "MatSetBlockSize");
  petsc_check(MatSeqAIJSetPreallocation(m_, 1, nullptr), "preallocation");
  petsc_check(MatMPIAIJSetPreallocation(m_, 1, nullptr, 0, nullptr), "preallocation");
  for (PetscInt i = first_; i < first_ + local_; ++i)
    petsc_check(MatSetValue(m_, i, i, mass[i], INSERT_VALUES), "MatSetValue");
  petsc_check(MatAssemblyBegin(m_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  petsc_check(MatAssemblyEnd(m_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  petsc_check(MatSetOption(m_, MAT_SYMMETRIC, PETSC_TRUE), "MatSetOption");
}

DistributedSystem::~DistributedSystem() {
  MatDestroy(&k_);
  MatDestroy(&m_);
  VecDestroy(&m_diag_);
}

}  // namespace granwave
