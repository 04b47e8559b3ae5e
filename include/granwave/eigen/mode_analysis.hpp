#pragma once
// What granwave makes of a list of modes (thesis 5.2.5, physics.md section 9): the
// frequency histogram (density of states), its largest peaks, and the dispersion
// amplitudes R(N_l) of eqs. 5.17-5.18. Plain arithmetic on arrays, no PETSc.
#include <cstdint>
#include <span>
#include <vector>

namespace granwave {

// f = sqrt(omega^2) / 2 pi; the tiny negative eigenvalues of zero modes give 0.
double frequency_of_eigenvalue(double eigenvalue);
double eigenvalue_of_frequency(double frequency_hz);

// Counts of `frequencies` in `bins` equal bins over [lo, hi] (the last bin includes hi).
std::vector<double> histogram(std::span<const double> frequencies, double lo, double hi, int bins);
std::vector<double> bin_edges(double lo, double hi, int bins);

// Centres of the `count` largest local maxima of a histogram (a maximum: no neighbour
// higher; a plateau counts once, at its first bin), largest first.
std::vector<double> largest_peaks(std::span<const double> counts, double lo, double hi, int count);

// Participation ratio of one mode (docs/theory.md "Mode localisation"): with
// w_i = m_i |u_i|^2 the mass-weighted squared translation of free particle i (the first
// three DOFs of its block), PR = (sum_i w_i)^2 / (N sum_i w_i^2). 1 when every particle
// carries the same share, 1/N when one particle carries all; 0 for a zero vector.
double participation_ratio(std::span<const double> vector, std::span<const double> block_mass,
                           int block_size);

// Least-squares fit of R1 cos(2 pi N z / L) + R2 sin(2 pi N z / L) to one displacement
// component of every free particle, for N = 1 .. n_wavenumbers; R = sqrt(R1^2 + R2^2).
class DispersionFitter {
 public:
  DispersionFitter(std::span<const double> z, double length, int n_wavenumbers);
  int n_wavenumbers() const { return n_; }
  // `component[i]`: the fitted component of particle i; writes n_wavenumbers amplitudes.
  void fit(std::span<const double> component, std::span<double> amplitude) const;

 private:
  int n_ = 0;
  std::size_t particles_ = 0;
  std::vector<double> cos_, sin_;  // [n * particles]
  std::vector<double> inverse_;    // [n * 3]: the normal equations' inverse (a, b, c)
};

}  // namespace granwave
