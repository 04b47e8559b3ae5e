#pragma once
// Early-time energy-transfer rates between mode numbers (thesis 5.2.3, physics.md 11).
//
// A standing wave of mode number kappa_i is inserted at t = 0 and the scaled amplitudes
// A~(kappa, t) = A(kappa, t) / sum_kappa' A(kappa', t) (thesis eq. 5.4) are recorded. At
// early times the inserted mode loses energy and every other mode gains it as t^2:
//   A~(kappa_i, t) = 1 - b^i t^2,    A~(kappa_j, t) = b^i_j t^2   (j != i),
// and the thesis finds the linear-growth law b^i_j = c_hat kappa_i kappa_j.
//
// Units. t is in seconds and A~ is a ratio of amplitudes (dimensionless), so b^i and b^i_j
// are in s^-2; kappa is a pure number, so c^i (b^i_j = c^i kappa_j) and c_hat
// (c^i = c_hat kappa_i) are in s^-2 too. The thesis's value c_hat = 3.4e4 is therefore
// 3.4e4 s^-2, as printed in its section 5.2.4; the "s^-1" in the captions of its Figs. 5.18
// and 5.19 is a slip. Cross-check: b^i = sum_{j != i} b^i_j = c_hat kappa_i (B(B+1)/2 -
// kappa_i) ~ 1.7e8 kappa_i s^-2 for B = 100, the slope ~1.9e8 of the thesis's Fig. 5.14.
//
// All fits are ordinary least squares through the origin in x = t^2 (no intercept: A~ is
// exactly 1 or 0 at t = 0 by construction). The standard error is the residual standard
// deviation with n - 1 degrees of freedom over sqrt(sum x^2), so it reflects the scatter the
// data actually show, not an assumed noise level.
#include <cstddef>
#include <span>
#include <vector>

namespace granwave::analysis {

struct RateFit {
  double rate = 0;            // the fitted coefficient (s^-2 for b, c^i and c_hat)
  double standard_error = 0;  // of `rate`, from the residuals (n - 1 degrees of freedom)
  std::size_t samples = 0;    // points in the fit
};

// Least squares without intercept over all the given samples (the caller picks the
// window). t in seconds, scaled = A~ of the inserted mode, model scaled = 1 - b t^2.
// Throws std::invalid_argument for different sizes, fewer than 2 samples, non-finite
// values or all t = 0.
RateFit fit_decay_rate(std::span<const double> t, std::span<const double> scaled);
// The same for a mode that was not inserted: model scaled = b t^2.
RateFit fit_growth_rate(std::span<const double> t, std::span<const double> scaled);
// The general through-origin fit y = rate * x that both use (also for c^i and c_hat).
RateFit fit_through_origin(std::span<const double> x, std::span<const double> y);

// Scaled amplitudes (thesis eq. 5.4) of one run.
struct ModeSpectra {
  std::vector<int> inserted;   // inserted mode numbers (1 or 2 of them)
  std::size_t bands = 0;       // B: kappa = 1..B
  std::vector<double> time;    // seconds since the insertion, time[0] = 0
  std::vector<double> scaled;  // scaled[s * bands + (kappa - 1)]
};

// Sample indices into ModeSpectra::time, both inclusive. The default is the thesis's
// window, the first 50 time steps when every step is sampled; sample 0 (t = 0) carries no
// information about the rate and is left out.
struct FitWindow {
  std::size_t first = 1;
  std::size_t last = 50;
};

struct TransferRates {
  int inserted = 0;           // kappa_i
  RateFit decay;              // b^i from A~(kappa_i) = 1 - b^i t^2
  std::vector<RateFit> into;  // b^i_j for kappa_j = 1..B (entry kappa_i - 1 is zero/unused)
  double sum_into = 0;        // sum_{j != i} b^i_j, for the consistency check b^i = sum
  RateFit c_i;                // fit b^i_j = c^i kappa_j over j != i (through the origin)
};

// The rates of the mono-chromatic run `spectra` (spectra.inserted must be {inserted}: in a
// bi-chromatic run the growth of a third mode cannot be split between the two sources).
// Needs bands >= 3 and window.first <= window.last < time.size(). Throws
// std::invalid_argument naming what is wrong.
TransferRates fit_transfer_rates(const ModeSpectra& spectra, int inserted, FitWindow window = {});

// The thesis's reading of the rates (its Fig. 5.14): at the one sample `sample` (t > 0),
// b^i_j = A~(kappa_j, t) / t^2 and b^i = (1 - A~(kappa_i, t)) / t^2, with no standard error
// (one point each); c^i is fitted as in fit_transfer_rates. A reading and a fit agree
// while A~ grows as t^2; where the growth bends over, the reading at an early sample is
// the closer to the t -> 0 rate. Needs 1 <= sample < time.size(); throws
// std::invalid_argument as fit_transfer_rates.
TransferRates read_transfer_rates(const ModeSpectra& spectra, int inserted, std::size_t sample);

// c^i = c_hat kappa_i, fitted through the origin over the given runs (at least 2; several
// runs of the same kappa_i, e.g. different packings, are simply more points).
struct LinearGrowth {
  std::vector<int> inserted;
  std::vector<RateFit> c_i;
  RateFit c_hat;
};
LinearGrowth fit_linear_growth(std::span<const TransferRates> rates);

}  // namespace granwave::analysis
