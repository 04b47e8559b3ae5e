// Throughput of IEEE square root and division per element on one core, with the data in
// L1: the arithmetic limit of the force pass (docs/performance.md, "Why the goals are
// missed"). scripts/bench_vector_math.sh compiles it for 256- and 512-bit vectors.
#include <chrono>
#include <cmath>
#include <cstdio>

namespace {

constexpr int kElements = 2048;  // 16 kB per array: three arrays stay in L1
constexpr int kRepetitions = 50000;

alignas(64) double a[kElements], b[kElements], c[kElements];

// ns per element of `body`, a loop over the arrays.
template <class Body>
double ns_per_element(Body body) {
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < kRepetitions; ++r) {
    body();
    asm volatile("" ::: "memory");  // keeps every repetition
  }
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  return seconds.count() / (double(kRepetitions) * kElements) * 1e9;
}

}  // namespace

int main() {
  for (int i = 0; i < kElements; ++i) a[i] = 1.0 + i * 1e-3, b[i] = 2.0 + i * 1e-4;
  const double root = ns_per_element([] {
    for (int i = 0; i < kElements; ++i) c[i] = std::sqrt(a[i]);
  });
  const double quotient = ns_per_element([] {
    for (int i = 0; i < kElements; ++i) c[i] = a[i] / b[i];
  });
  const double inverse_root = ns_per_element([] {
    for (int i = 0; i < kElements; ++i) c[i] = 1.0 / std::sqrt(a[i] + b[i]);
  });
  const double multiply_add = ns_per_element([] {
    for (int i = 0; i < kElements; ++i) c[i] = a[i] * b[i] + c[i];
  });
  std::printf("ns per element: sqrt %.3f  division %.3f  1/sqrt %.3f  multiply+add %.3f\n", root,
              quotient, inverse_root, multiply_add);
}
