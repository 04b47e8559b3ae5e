#pragma once
// The dense reference: every eigenvalue of K x = omega^2 M x (M diagonal) with LAPACK's
// divide-and-conquer dsyevd on M^-1/2 K M^-1/2. O(n^3) time and n^2 memory: for tests and
// the performance baseline of docs/performance.md, not for large packings.
#include <vector>

namespace granwave {

// `stiffness`: n x n row-major (symmetric); `mass`: the n diagonal entries. Returns the
// eigenvalues in increasing order. `with_vectors` makes LAPACK compute the eigenvectors
// too (then dropped), for timing it against a solver that returns them. Throws
// std::runtime_error if LAPACK fails.
std::vector<double> dense_eigenvalues(std::vector<double> stiffness,
                                      const std::vector<double>& mass, bool with_vectors = false);

}  // namespace granwave
