#include "granwave/lattice/hermitian_eigen.hpp"

#include <stdexcept>
#include <string>

extern "C" void zhegv_(const int* itype, const char* jobz, const char* uplo, const int* n,
                       std::complex<double>* a, const int* lda, std::complex<double>* b,
                       const int* ldb, double* w, std::complex<double>* work, const int* lwork,
                       double* rwork, int* info);

namespace granwave {

Eigenpairs6 solve_generalized_hermitian(const Matrix6& K, const Matrix6& M) {
  Eigenpairs6 out;
  out.vectors = K;  // zhegv overwrites A with the eigenvectors
  Matrix6 b = M;
  const int itype = 1, n = 6, lda = 6;
  const char jobz = 'V', uplo = 'U';
  constexpr int kWork = 6 * 64;
  std::array<Complex, kWork> work{};
  std::array<double, 3 * 6 - 2> rwork{};
  const int lwork = kWork;
  int info = 0;
  zhegv_(&itype, &jobz, &uplo, &n, out.vectors.a.data(), &lda, b.a.data(), &lda, out.values.data(),
         work.data(), &lwork, rwork.data(), &info);
  if (info != 0)
    throw std::runtime_error("zhegv failed with info = " + std::to_string(info) +
                             (info > n ? " (mass matrix not positive definite)" : ""));
  return out;
}

}  // namespace granwave
