#include "granwave/eigen/petsc_system.hpp"

#include <slepcsys.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "granwave/config/input.hpp"

namespace granwave {

namespace {

// PETSc's own sentence for the latest error ("Input string banana has no numeric value"),
// which the error code alone does not carry.
std::string last_petsc_message;

PetscErrorCode remember_message(MPI_Comm, int, const char*, const char*, PetscErrorCode code,
                                PetscErrorType type, const char* message, void*) {
  if (type == PETSC_ERROR_INITIAL) last_petsc_message = message ? message : "";
  return code;
}

std::string describe(PetscErrorCode code) {
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  std::string out = text ? text : "unknown error";
  if (!last_petsc_message.empty()) out += ": " + last_petsc_message;
  return out + " (code " + std::to_string(code) + ")";
}

}  // namespace

void petsc_check(PetscErrorCode code, const char* what) {
  if (code == 0) return;
  throw std::runtime_error(std::string("PETSc/SLEPc: ") + what + " failed: " + describe(code));
}

[[noreturn]] void throw_petsc_option_error(PetscErrorCode code) {
  throw InputError("command line", 0, "", "a PETSc/SLEPc option was refused: " + describe(code));
}

namespace {

// PETSc option names start with '-' and a letter; "-1e-3" is a value.
bool is_option_name(const std::string& word) {
  return word.size() > 1 && word[0] == '-' && std::isalpha(static_cast<unsigned char>(word[1]));
}

}  // namespace

PetscSession::PetscSession(const std::vector<std::string>& options) {
  for (const std::string& word : options)
    if (is_option_name(word)) given_.push_back(word);
  petsc_check(SlepcInitialize(nullptr, nullptr, nullptr, nullptr), "SlepcInitialize");
  // Errors come back as codes that petsc_check turns into exceptions, with one message.
  if (!std::getenv("GRANWAVE_PETSC_TRACEBACK"))
    petsc_check(PetscPushErrorHandler(remember_message, nullptr), "PetscPushErrorHandler");
  std::string text;
  for (const std::string& o : options) text += (text.empty() ? "" : " ") + o;
  if (!text.empty()) petsc_check(PetscOptionsInsertString(nullptr, text.c_str()), "options");
}

PetscSession::~PetscSession() {
  if (!std::getenv("GRANWAVE_PETSC_TRACEBACK")) PetscPopErrorHandler();
  SlepcFinalize();
}

void PetscSession::require_all_used() const {
  std::string unused;
  for (const std::string& name : given_) {
    PetscBool used = PETSC_FALSE;
    petsc_check(PetscOptionsUsed(nullptr, name.c_str() + 1, &used), "PetscOptionsUsed");
    if (!used) unused += (unused.empty() ? "" : ", ") + name;
  }
  if (!unused.empty())
    throw InputError("command line", 0, "",
                     "PETSc/SLEPc option(s) " + unused +
                         " were not used: misspelt, or for a solver that eigen.method does not "
                         "use (eigen.method = \"dos\" with the kpm estimator solves no "
                         "eigenproblem)");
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
