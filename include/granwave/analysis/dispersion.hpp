#pragma once
// Dispersion relation from a space-time record (physics.md 8, thesis 4.1.3 and 5.1.3):
// the amplitude image of the 2D transform over (time, layer), its power-weighted ridge,
// the lattice sine fit, and for disordered packings the cut-off weighted mean wave number
// per frequency and the band gaps it shows.
#include <numbers>
#include <span>
#include <string>
#include <vector>

namespace granwave {

// |F(f, k)| in centred order on both axes (see spectrum.hpp for the sign convention):
// a wave moving towards +z at f > 0 has k > 0. amplitude is [frequency.size(),
// wavenumber.size()] row-major.
struct DispersionImage {
  std::vector<double> frequency;   // [T] Hz, ascending, 0 at index T/2
  std::vector<double> wavenumber;  // [L] 1/m (= 1/lambda), ascending, 0 at index L/2
  std::vector<double> amplitude;   // [T, L]
  double at(std::size_t f, std::size_t k) const { return amplitude[f * wavenumber.size() + k]; }
};

// samples: [T, L] row-major (one column per layer, equally spaced by dz), sampled every dt.
DispersionImage dispersion_image(std::span<const double> samples, std::size_t rows,
                                 std::size_t columns, double dt, double dz);

// omega_max(k) = sum_f F^phi omega / sum_f F^phi over the frequencies f > 0, for every
// wave-number bin of the image (rad/s; NaN for an empty column). The f = 0 row is left
// out: it holds the static part of the field (the stress behind a held layer shift, the
// drift of a displacement), never a wave, since a branch through the origin has omega > 0
// at every k != 0.
std::vector<double> ridge(const DispersionImage& image, double phi);

// Least-squares fit omega(k) = omega0 sin(|k| l0 / 2) to the ridge over the k > 0 bins
// (or the k < 0 bins with `negative_branch`) with |k| l0 <= max_kl0, each weighted by the
// power sum_{f > 0} F^2 of its column so that columns without signal do not pull the fit.
// Returns omega0 in rad/s, NaN when no column counts.
double fit_sine_branch(const DispersionImage& image, std::span<const double> ridge_omega,
                       double layer_spacing, bool negative_branch = false,
                       double max_kl0 = std::numbers::pi);

// The sine fit, checked: omega0 sin(|k| l0 / 2) describes the branch only if the fits over
// the whole half zone and over its long-wave half (|k| l0 <= pi/2) agree to `tolerance`.
// They do not when the branch is not a sine (S waves with tangential springs bend it,
// thesis Fig. 4.7) or when the ridge follows something else than one branch. Then omega0
// is NaN and `refusal` says why. On the P runs (regular, polydisperse, Hertz, damped) the
// two fits agree to 0.01-1.7 %; on the S runs with k_t/k_n = 0.2, 1 and 2 they are 4, 9
// and 12 % apart (docs/analysis.md).
inline constexpr double kSineShapeTolerance = 0.02;
struct SineBranchFit {
  double omega0 = 0.0;     // rad/s; NaN when refused
  double whole = 0.0;      // the fit over 0 < |k| l0 <= pi
  double long_wave = 0.0;  // the fit over 0 < |k| l0 <= pi/2
  std::string refusal;     // empty when omega0 is reported
};
SineBranchFit checked_sine_branch(const DispersionImage& image, std::span<const double> ridge_omega,
                                  double layer_spacing, bool negative_branch = false,
                                  double tolerance = kSineShapeTolerance);

// Cut-off weighted mean wave number per frequency (thesis 5.1.3): for each frequency
// f >= 0, the mean of k > 0 weighted by F over the bins where F exceeds
// `cutoff_factor` times the mean of F over the whole image. NaN where no bin exceeds it.
struct MeanWavenumber {
  std::vector<double> frequency;   // Hz, the f >= 0 rows
  std::vector<double> wavenumber;  // 1/m, NaN in a gap
  double cutoff = 0.0;             // the amplitude cut-off used
};
MeanWavenumber mean_wavenumber(const DispersionImage& image, double cutoff_factor);

// Frequency ranges [lo, hi] (Hz) of consecutive rows without a mean wave number, between
// the first and the last row that has one (gaps inside the transmitted range).
std::vector<std::pair<double, double>> band_gaps(const MeanWavenumber& mean);

}  // namespace granwave
