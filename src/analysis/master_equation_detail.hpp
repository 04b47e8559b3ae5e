#pragma once
// The two solution methods of granwave/analysis/master_equation.hpp, on checked inputs.
#include <cstddef>
#include <span>
#include <vector>

namespace granwave::analysis::detail {

// G = into with the diagonal replaced by -b^j (row-major, B x B): dq/dtau = G q, and every
// column of G sums to zero.
std::vector<double> generator(std::span<const double> into, std::size_t bands);

// q0 normalised to unit sum; results q[n * B + band] at tau[n].
std::vector<double> solve_by_symmetric_eigen(std::span<const double> generator, std::size_t bands,
                                             std::span<const double> q0,
                                             std::span<const double> tau);
std::vector<double> solve_by_uniformization(std::span<const double> generator, std::size_t bands,
                                            std::span<const double> q0,
                                            std::span<const double> tau);

}  // namespace granwave::analysis::detail
