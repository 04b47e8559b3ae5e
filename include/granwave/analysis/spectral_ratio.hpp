#pragma once
// Spectral ratio technique (thesis chapter 2, physics.md 8): complex wave number, phase
// and group velocity and attenuation from the signals of two receivers dx apart.
#include <span>
#include <vector>

namespace granwave {

struct SpectralRatioOptions {
  // Relative noise floor: a frequency is usable when both |A1| and |A2| exceed
  // noise_floor times their own largest value.
  double noise_floor = 1e-2;
  // The band starts at this bin at the lowest (bin 0 is the mean; bin 1 has one period in
  // the window and suffers most from the truncated record).
  std::size_t first_bin = 2;
  // The constant-Q estimate assumes a non-dispersive band: it is fitted over the lowest
  // part of the usable band, f <= f_lo + constant_q_fraction (f_hi - f_lo).
  double constant_q_fraction = 0.2;
};

// Everything over the usable band: the contiguous run of usable frequencies starting at the
// first usable bin >= first_bin. g = ln(A2/A1) with the phase unwrapped from the lowest
// frequency, continued from 0 at omega = 0 (the nearest 2 pi branch to omega * dt_est).
struct SpectralRatio {
  std::vector<double> frequency;    // Hz
  std::vector<double> amplitude_1;  // |A1|, |A2| (signal units times s)
  std::vector<double> amplitude_2;
  std::vector<double> re_k, im_k;      // rad/m; Im k = -Re g / dx (constant of eq. 2.7 = 0)
  std::vector<double> phase_velocity;  // m/s, omega / Re k
  std::vector<double> group_velocity;  // m/s, d omega / d Re k (centred differences)
  std::vector<double> inv_q;           // 2 Im k / Re k
  // Constant-Q estimate (eqs. 2.10-2.11) from the slope of a straight-line fit of g over
  // the low part of the band (options.constant_q_fraction): 1/v_p = Im(dg/domega)/dx, 1/Q = -2 v_p
  // Re(dg/domega)/dx.
  double constant_q_velocity = 0.0;
  double constant_q_inv_q = 0.0;
};

// signal_1 at the receiver nearer to the source, signal_2 at distance dx (> 0) further on,
// both sampled every dt over the same window. Empty band if nothing is usable.
SpectralRatio spectral_ratio(std::span<const double> signal_1, std::span<const double> signal_2,
                             double dt, double dx, const SpectralRatioOptions& options = {});

}  // namespace granwave
