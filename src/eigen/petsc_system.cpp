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

namespace {

// Nonzeros per row (scalar) or blocks per block row (blocked) inside and outside this
// rank's diagonal block, exactly: PETSc then never reallocates during assembly.
struct Preallocation {
  std::vector<PetscInt> inside, outside;
};

Preallocation count_nonzeros(const BlockRows& rows, BlockRange range, MatrixStorage storage) {
  const int bs = rows.block_size;
  const bool blocked = storage == MatrixStorage::blocked;
  const std::size_t n = static_cast<std::size_t>(rows.rows() * (blocked ? 1 : bs));
  Preallocation p{std::vector<PetscInt>(n), std::vector<PetscInt>(n)};
  for (std::int64_t r = 0; r < rows.rows(); ++r) {
    const std::int64_t row = range.first + r;
    PetscInt inside = 0, outside = 0;
    for (std::int64_t e = rows.offset[r]; e < rows.offset[r + 1]; ++e) {
      const std::int64_t column = rows.column[e];
      if (blocked && column < row) continue;  // the lower triangle is the upper's mirror
      (column >= range.first && column < range.end ? inside : outside) += blocked ? 1 : bs;
    }
    for (int a = 0; a < (blocked ? 1 : bs); ++a) {
      p.inside[r * (blocked ? 1 : bs) + a] = inside;
      p.outside[r * (blocked ? 1 : bs) + a] = outside;
    }
  }
  return p;
}

Mat create_stiffness(MPI_Comm comm, PetscInt local, PetscInt n, int bs, const Preallocation& p,
                     MatrixStorage storage) {
  Mat k = nullptr;
  petsc_check(MatCreate(comm, &k), "MatCreate");
  petsc_check(MatSetSizes(k, local, local, n, n), "MatSetSizes");
  if (storage == MatrixStorage::blocked) {
    petsc_check(MatSetType(k, MATSBAIJ), "MatSetType");
    petsc_check(MatSeqSBAIJSetPreallocation(k, bs, 0, p.inside.data()), "preallocation");
    petsc_check(MatMPISBAIJSetPreallocation(k, bs, 0, p.inside.data(), 0, p.outside.data()),
                "preallocation");
  } else {
    petsc_check(MatSetType(k, MATAIJ), "MatSetType");
    petsc_check(MatSetBlockSize(k, bs), "MatSetBlockSize");
    petsc_check(MatSeqAIJSetPreallocation(k, 0, p.inside.data()), "preallocation");
    petsc_check(MatMPIAIJSetPreallocation(k, 0, p.inside.data(), 0, p.outside.data()),
                "preallocation");
  }
  petsc_check(MatSetOption(k, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE), "MatSetOption");
  return k;
}

}  // namespace

DistributedSystem::DistributedSystem(const FrozenNetwork& net, BlockRange range, MPI_Comm comm,
                                     MatrixStorage storage)
    : comm_(comm), bs_(net.model.block_size()), storage_(storage) {
  n_ = static_cast<PetscInt>(net.n_dofs());
  first_ = static_cast<PetscInt>(range.first * bs_);
  local_ = static_cast<PetscInt>((range.end - range.first) * bs_);
  const BlockRows rows = stiffness_rows(net, range.first, range.end);
  k_ = create_stiffness(comm, local_, n_, bs_, count_nonzeros(rows, range, storage), storage);

  const std::vector<double> mass = granwave::mass_diagonal(net);
  double bound = 0.0;
  for (std::int64_t r = 0; r < rows.rows(); ++r) {
    const PetscInt row = static_cast<PetscInt>(range.first + r);
    std::vector<double> disc(bs_, 0.0);
    for (std::int64_t e = rows.offset[r]; e < rows.offset[r + 1]; ++e) {
      const PetscInt column = static_cast<PetscInt>(rows.column[e]);
      const double* block = rows.values.data() + e * bs_ * bs_;
      if (storage == MatrixStorage::scalar || column >= row)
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
