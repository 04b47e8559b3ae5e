// The all-modes path of `granwave eigen` against the dense LAPACK baseline on the same
// matrix (docs/performance.md "Eigenmodes: sparse slicing vs dense dsyevd"). Plain program,
// one process: builds the packing of INPUT.toml, freezes its network, then times
//   slicing   the SLEPc spectrum-slicing solve of every mode (eigenvectors included)
//   dsyevd-N  LAPACK dsyevd on the dense M^-1/2 K M^-1/2, eigenvalues only
//   dsyevd-V  the same with eigenvectors (skipped with --no-vectors)
// and prints wall and CPU times (the machine is shared: CPU time is the steadier number)
// and the largest eigenvalue difference between the two.
//   bench_eigen_dense INPUT.toml [--set key=value]... [--no-vectors] [--no-slicing]
//                     [--repeat R]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "granwave/config/input.hpp"
#include "granwave/eigen/dense_baseline.hpp"
#include "granwave/eigen/eigen_analysis.hpp"
#include "granwave/eigen/frozen_network.hpp"
#include "granwave/eigen/spectrum.hpp"
#include "granwave/simulation/setup.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_eigen_dense INPUT.toml [--set k=v]... [--no-vectors]\n");
    return 2;
  }
  std::vector<std::string> overrides;
  bool vectors = true, slicing = true;
  int repeat = 1;
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--set" && k + 1 < argc) overrides.push_back(argv[++k]);
    if (a == "--no-vectors") vectors = false;
    if (a == "--no-slicing") slicing = false;
    if (a == "--repeat" && k + 1 < argc) repeat = std::stoi(argv[++k]);
  }
  const granwave::Input input = granwave::load_input(argv[1], overrides);
  const granwave::Packing packing = granwave::build_packing(input);
  const granwave::FrozenNetwork net =
      granwave::freeze_network(packing, granwave::spring_model(input));
  std::printf("n_dofs %lld\n", static_cast<long long>(net.n_dofs()));

  granwave::PetscSession session;
  std::vector<double> sparse;
  for (int r = 0; r < repeat && slicing; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu = cpu_seconds();
    const granwave::DistributedSystem system(net, {0, net.n_blocks()}, PETSC_COMM_SELF);
    const double bound = system.eigenvalue_bound() * 1.001;
    std::size_t kept = 0;
    sparse = granwave::eigenpairs_in_interval(
        system, -1e-3 * bound, bound, true,
        [&](double, std::span<const double> x) { kept += x.size(); });
    std::printf("slicing   %.3f s wall %.3f s CPU (%zu modes, vectors gathered: %zu values)\n",
                seconds_since(start), cpu_seconds() - cpu, sparse.size(), kept);
  }
  const std::vector<double> k = granwave::dense_stiffness(net);
  const std::vector<double> m = granwave::mass_diagonal(net);
  std::vector<double> dense;
  for (bool with_vectors : {false, true}) {
    if (with_vectors && !vectors) continue;
    for (int r = 0; r < repeat; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const double cpu = cpu_seconds();
      dense = granwave::dense_eigenvalues(k, m, with_vectors);
      std::printf("dsyevd-%c  %.3f s wall %.3f s CPU\n", with_vectors ? 'V' : 'N',
                  seconds_since(start), cpu_seconds() - cpu);
    }
  }
  double worst = 0.0;
  if (dense.size() == sparse.size())
    for (std::size_t i = 0; i < dense.size(); ++i)
      worst = std::max(worst, std::abs(dense[i] - sparse[i]) / dense.back());
  std::printf("max |lambda_dense - lambda_slicing| / lambda_max = %.3g\n", worst);
  return 0;
}
