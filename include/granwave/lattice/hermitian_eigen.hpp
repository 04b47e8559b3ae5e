#pragma once
// The 6x6 generalised Hermitian eigenproblem K U = lambda M U (M positive definite),
// solved with LAPACK's zhegv.
#include <array>

#include "granwave/lattice/bloch_matrix.hpp"

namespace granwave {

struct Eigenpairs6 {
  std::array<double, 6> values{};  // ascending
  Matrix6 vectors;                 // column j belongs to values[j]; U^H M U = 1
};

// Throws std::runtime_error if LAPACK fails (M not positive definite, no convergence).
Eigenpairs6 solve_generalized_hermitian(const Matrix6& K, const Matrix6& M);

}  // namespace granwave
