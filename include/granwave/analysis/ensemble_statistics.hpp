#pragma once
// Element-wise statistics over the realizations of an ensemble (physics.md 5 and 11):
// the quantity averaged is whatever each realization contributes, e.g. its |F|, so that
// averaging happens in Fourier space when the series are spectra.
#include <span>
#include <vector>

namespace granwave {

struct MeanAndError {
  std::vector<double> mean;
  std::vector<double> standard_error;  // sample standard deviation / sqrt(n); 0 for n = 1
};

// Over n >= 1 series of the same length. Throws std::invalid_argument otherwise.
MeanAndError mean_and_standard_error(std::span<const std::span<const double>> series);

}  // namespace granwave
