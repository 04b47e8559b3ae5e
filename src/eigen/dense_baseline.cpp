#include "granwave/eigen/dense_baseline.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

extern "C" void dsyevd_(const char* jobz, const char* uplo, const int* n, double* a, const int* lda,
                        double* w, double* work, const int* lwork, int* iwork, const int* liwork,
                        int* info);

namespace granwave {

std::vector<double> dense_eigenvalues(std::vector<double> k, const std::vector<double>& mass,
                                      bool with_vectors) {
  const int n = static_cast<int>(mass.size());
  if (k.size() != static_cast<std::size_t>(n) * n)
    throw std::invalid_argument("dense_eigenvalues: stiffness is not n x n");
  std::vector<double> scale(n);
  for (int i = 0; i < n; ++i) scale[i] = 1.0 / std::sqrt(mass[i]);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) k[static_cast<std::size_t>(i) * n + j] *= scale[i] * scale[j];
  std::vector<double> w(n);
  int info = 0, lwork = -1, liwork = -1, iwork_query = 0;
  double work_query = 0.0;
  const char jobz = with_vectors ? 'V' : 'N', uplo = 'U';
  dsyevd_(&jobz, &uplo, &n, k.data(), &n, w.data(), &work_query, &lwork, &iwork_query, &liwork,
          &info);
  lwork = static_cast<int>(work_query);
  liwork = iwork_query;
  std::vector<double> work(std::max(lwork, 1));
  std::vector<int> iwork(std::max(liwork, 1));
  dsyevd_(&jobz, &uplo, &n, k.data(), &n, w.data(), work.data(), &lwork, iwork.data(), &liwork,
          &info);
  if (info != 0) throw std::runtime_error("dsyevd failed, info = " + std::to_string(info));
  return w;
}

}  // namespace granwave
