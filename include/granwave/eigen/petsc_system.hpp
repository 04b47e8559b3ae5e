#pragma once
// PETSc/SLEPc side of the eigen layer: the library session and the distributed
// generalized problem K x = omega^2 M x assembled from the frozen network's block rows.
#include <mpi.h>
#include <petscmat.h>

#include <string>
#include <vector>

#include "granwave/eigen/frozen_network.hpp"

namespace granwave {

// Throws std::runtime_error with PETSc's message when `code` is an error.
void petsc_check(PetscErrorCode code, const char* what);
// Throws InputError (bad input, exit 2) with PETSc's message for an error PETSc raised
// while reading its options (a value that does not parse, an unknown type name).
[[noreturn]] void throw_petsc_option_error(PetscErrorCode code);

// SlepcInitialize/SlepcFinalize around a scope. MPI may already be running (the driver
// under mpirun); then PETSc leaves it running. `options` are PETSc options as on a PETSc
// command line ("-eps_tol", "1e-12", ...), inserted after the defaults set by the solvers
// (granwave's defaults only fill options the user did not give).
class PetscSession {
 public:
  explicit PetscSession(const std::vector<std::string>& options = {});
  ~PetscSession();
  // Throws InputError naming every option the user gave that no solver read (a misspelt
  // option, or one for a solver this eigen.method does not use). Local: no collective.
  void require_all_used() const;
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;

 private:
  std::vector<std::string> given_;  // the option names the user gave, "-eps_tol", ...
};

// Sets a PETSc option unless the user already gave it.
void set_default_option(const char* name, const char* value);

// How K is stored. `scalar`: MPIAIJ with block size bs (PETSc groups its identical rows
// into inodes), what every method uses. `blocked`: MPISBAIJ, bs x bs blocks of the upper
// triangle only, one index per block: a third of the bytes, but Debian's PETSc 3.18 runs
// its products through BLAS dgemv per block, twice the CPU time of `scalar`
// (docs/performance.md, "Density of states"); kept for the comparison and its test.
enum class MatrixStorage { scalar, blocked };

// K (block size 3 or 6, rows of this rank = its slab) and the diagonal of M.
class DistributedSystem {
 public:
  DistributedSystem(const FrozenNetwork& network, BlockRange rows, MPI_Comm comm,
                    MatrixStorage storage = MatrixStorage::scalar);
  ~DistributedSystem();
  DistributedSystem(const DistributedSystem&) = delete;
  DistributedSystem& operator=(const DistributedSystem&) = delete;

  Mat stiffness() const { return k_; }
  Mat mass() const { return m_; }
  Vec mass_diagonal() const { return m_diag_; }
  MPI_Comm comm() const { return comm_; }
  PetscInt n_dofs() const { return n_; }
  PetscInt first_dof() const { return first_; }
  PetscInt local_dofs() const { return local_; }
  int block_size() const { return bs_; }
  MatrixStorage storage() const { return storage_; }
  // Upper bound of the largest eigenvalue omega^2 (Gershgorin discs of M^-1/2 K M^-1/2).
  double eigenvalue_bound() const { return bound_; }

 private:
  MPI_Comm comm_;
  Mat k_ = nullptr, m_ = nullptr;
  Vec m_diag_ = nullptr;
  PetscInt n_ = 0, first_ = 0, local_ = 0;
  int bs_ = 3;
  MatrixStorage storage_ = MatrixStorage::scalar;
  double bound_ = 0.0;
};

}  // namespace granwave
