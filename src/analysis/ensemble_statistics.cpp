#include "granwave/analysis/ensemble_statistics.hpp"

#include <cmath>
#include <stdexcept>

namespace granwave {

MeanAndError mean_and_standard_error(std::span<const std::span<const double>> series) {
  if (series.empty()) throw std::invalid_argument("ensemble statistics: no series");
  const std::size_t n = series.front().size();
  const double count = static_cast<double>(series.size());
  MeanAndError out;
  out.mean.assign(n, 0.0);
  out.standard_error.assign(n, 0.0);
  for (std::span<const double> x : series) {
    if (x.size() != n)
      throw std::invalid_argument("ensemble statistics: series of different lengths");
    for (std::size_t i = 0; i < n; ++i) out.mean[i] += x[i];
  }
  for (double& m : out.mean) m /= count;
  if (series.size() < 2) return out;
  for (std::span<const double> x : series)
    for (std::size_t i = 0; i < n; ++i)
      out.standard_error[i] += (x[i] - out.mean[i]) * (x[i] - out.mean[i]);
  for (double& s : out.standard_error) s = std::sqrt(s / (count - 1.0) / count);
  return out;
}

}  // namespace granwave
