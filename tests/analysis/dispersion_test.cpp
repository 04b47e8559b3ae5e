// A synthetic wave field with a prescribed dispersion relation omega(k) must come back
// from the 2D transform, the ridge and the sine fit; a band without waves is a gap.
#include "granwave/analysis/dispersion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace granwave {
namespace {

constexpr double kPi = std::numbers::pi;

struct Field {
  std::size_t rows = 1200, columns = 200;
  double dt = 1e-6, dz = 1.4135e-3;
  std::vector<double> samples;
};

// Sum over the positive wave-number bins of waves cos(k z - omega(k) t) moving towards +z,
// with amplitudes falling off towards the zone edge. Modes whose frequency lies in
// [gap_lo, gap_hi] (Hz) are left out.
Field branch_waves(const std::function<double(double)>& omega_of_k, double gap_lo = -1.0,
                   double gap_hi = -1.0) {
  Field f;
  f.samples.assign(f.rows * f.columns, 0.0);
  for (std::size_t m = 1; m < f.columns / 2; ++m) {
    const double k = 2 * kPi * static_cast<double>(m) / (static_cast<double>(f.columns) * f.dz);
    const double omega = omega_of_k(k);
    if (omega / (2 * kPi) >= gap_lo && omega / (2 * kPi) <= gap_hi) continue;
    const double amplitude = std::exp(-static_cast<double>(m) / 60.0);
    for (std::size_t t = 0; t < f.rows; ++t)
      for (std::size_t z = 0; z < f.columns; ++z)
        f.samples[t * f.columns + z] += amplitude * std::cos(k * static_cast<double>(z) * f.dz -
                                                             omega * static_cast<double>(t) * f.dt);
  }
  return f;
}

// The lattice branch omega = omega0 sin(k l0 / 2).
Field lattice_waves(double omega0, double gap_lo = -1.0, double gap_hi = -1.0) {
  const double dz = Field{}.dz;
  return branch_waves([=](double k) { return omega0 * std::sin(k * dz / 2); }, gap_lo, gap_hi);
}

TEST(Dispersion, ImageAxesAreCentredWithUnitsOfTheSampling) {
  const Field f = lattice_waves(3.09e5);
  const DispersionImage image = dispersion_image(f.samples, f.rows, f.columns, f.dt, f.dz);
  ASSERT_EQ(image.frequency.size(), f.rows);
  ASSERT_EQ(image.wavenumber.size(), f.columns);
  EXPECT_EQ(image.frequency[f.rows / 2], 0.0);
  EXPECT_EQ(image.wavenumber[f.columns / 2], 0.0);
  EXPECT_NEAR(image.frequency[f.rows / 2 + 1], 1.0 / (f.rows * f.dt), 1e-6);         // Hz
  EXPECT_NEAR(image.wavenumber[f.columns / 2 + 1], 1.0 / (f.columns * f.dz), 1e-9);  // 1/m
  EXPECT_NEAR(image.wavenumber.front(), -0.5 / f.dz, 1e-9);  // the zone edge, 1/(2 l0)
}

TEST(Dispersion, RidgeAndSineFitRecoverOmega0) {
  const double omega0 = 3.09176e5;  // 2 V / l0 for V = 218.51 m/s
  const Field f = lattice_waves(omega0);
  const DispersionImage image = dispersion_image(f.samples, f.rows, f.columns, f.dt, f.dz);
  const std::vector<double> omega = ridge(image, 4.0);
  // Every populated k > 0 column has its ridge within a frequency bin of omega(k).
  const double bin = 2 * kPi / (f.rows * f.dt);
  for (std::size_t c = f.columns / 2 + 1; c < f.columns; ++c) {
    const double k = 2 * kPi * image.wavenumber[c];
    EXPECT_NEAR(omega[c], omega0 * std::sin(k * f.dz / 2), bin) << "k bin " << c;
  }
  const double fitted = fit_sine_branch(image, omega, f.dz);
  EXPECT_NEAR(fitted, omega0, 2e-3 * omega0);
  // Nothing travels towards -z: the k < 0 columns hold no power, so their fit is a guess
  // that must not be mistaken for the branch... but the ridge there is still defined.
  EXPECT_FALSE(std::isnan(fit_sine_branch(image, omega, f.dz, true)));
}

// A held layer shift leaves a static stress behind the front; its f = 0 row is far louder
// than the wave in every column (the thesis's sigma_zz pulse pulled omega0 to 53317 rad/s
// this way). The ridge and the fit must see the branch through it.
TEST(Dispersion, StaticPartOfTheFieldDoesNotPullTheSineFit) {
  const double omega0 = 3.09176e5;
  Field f = lattice_waves(omega0);
  for (std::size_t t = 0; t < f.rows; ++t)
    for (std::size_t z = 0; z < f.columns; ++z)
      f.samples[t * f.columns + z] += 2000.0 * (1.0 - static_cast<double>(z) / f.columns);
  const DispersionImage image = dispersion_image(f.samples, f.rows, f.columns, f.dt, f.dz);
  // The static part is louder than the branch: it would win the ridge if it counted.
  const std::size_t c = f.columns / 2 + 20, row0 = f.rows / 2;
  double loudest_wave = 0.0;
  for (std::size_t r = row0 + 1; r < f.rows; ++r)
    loudest_wave = std::max(loudest_wave, image.at(r, c));
  ASSERT_GT(image.at(row0, c), 10.0 * loudest_wave);
  const SineBranchFit fit = checked_sine_branch(image, ridge(image, 4.0), f.dz);
  EXPECT_TRUE(fit.refusal.empty()) << fit.refusal;
  EXPECT_NEAR(fit.omega0, omega0, 2e-3 * omega0);
  EXPECT_NEAR(fit.long_wave, omega0, 2e-3 * omega0);
}

// A branch that is not a sine (here omega = v k, stiffer than any sine at short waves, as
// the S branch with k_t/k_n = 2) has no omega0: the whole-zone fit (~1.17 x 2v/l0) and
// the long-wave fit disagree, and the fit is refused with the two numbers.
TEST(Dispersion, BranchThatIsNotASineIsRefusedWithTheReason) {
  const double v = 267.48, dz = Field{}.dz;
  const Field f = branch_waves([=](double k) { return v * k; });
  const DispersionImage image = dispersion_image(f.samples, f.rows, f.columns, f.dt, f.dz);
  const SineBranchFit fit = checked_sine_branch(image, ridge(image, 4.0), f.dz);
  EXPECT_TRUE(std::isnan(fit.omega0));
  EXPECT_GT(fit.whole / fit.long_wave - 1.0, 0.05);
  EXPECT_NEAR(fit.long_wave, 2 * v / dz, 0.06 * 2 * v / dz);  // near the slope, above it
  EXPECT_NE(fit.refusal.find("not the sine"), std::string::npos) << fit.refusal;
  // A sine with the same slope passes the same check.
  const Field sine = lattice_waves(2 * v / dz);
  const DispersionImage sine_image =
      dispersion_image(sine.samples, sine.rows, sine.columns, sine.dt, sine.dz);
  const SineBranchFit sine_fit = checked_sine_branch(sine_image, ridge(sine_image, 4.0), sine.dz);
  EXPECT_TRUE(sine_fit.refusal.empty()) << sine_fit.refusal;
  EXPECT_NEAR(sine_fit.omega0, 2 * v / dz, 2e-3 * 2 * v / dz);
}

TEST(Dispersion, ImageWithoutSignalIsRefused) {
  const Field f;
  const std::vector<double> zero(f.rows * f.columns, 0.0);
  const DispersionImage image = dispersion_image(zero, f.rows, f.columns, f.dt, f.dz);
  const SineBranchFit fit = checked_sine_branch(image, ridge(image, 4.0), f.dz);
  EXPECT_TRUE(std::isnan(fit.omega0));
  EXPECT_NE(fit.refusal.find("no k > 0 column"), std::string::npos) << fit.refusal;
}

// The thesis's 6 x mean suits a DEM image full of small coefficients; this synthetic one
// is empty but for the branch, so its mean is tiny and the sinc tails of off-bin modes
// would pass 6 x mean.
constexpr double kCutoff = 100;
TEST(Dispersion, MeanWavenumberFollowsTheBranchAndShowsAGap) {
  const double omega0 = 3.09176e5;
  const double gap_lo = 18e3, gap_hi = 21e3;  // Hz
  const Field f = lattice_waves(omega0, gap_lo, gap_hi);
  const DispersionImage image = dispersion_image(f.samples, f.rows, f.columns, f.dt, f.dz);
  const MeanWavenumber mean = mean_wavenumber(image, kCutoff);
  ASSERT_EQ(mean.frequency.size(), f.rows / 2);
  // Below the gap the mean wave number is the inverse of the branch: k = (2/l0) asin(w/w0).
  int checked = 0;
  for (std::size_t i = 0; i < mean.frequency.size(); ++i) {
    if (std::isnan(mean.wavenumber[i]) || mean.frequency[i] > 15e3) continue;
    const double w = 2 * kPi * mean.frequency[i];
    const double k = 2.0 / f.dz * std::asin(w / omega0) / (2 * kPi);
    EXPECT_NEAR(mean.wavenumber[i], k, 1.0 / (f.columns * f.dz)) << mean.frequency[i] << " Hz";
    ++checked;
  }
  EXPECT_GT(checked, 5);
  const auto gaps = band_gaps(mean);
  bool found = false;
  for (const auto& [lo, hi] : gaps)
    if (lo < 19.5e3 && hi > 19.5e3) {
      found = true;
      EXPECT_GT(lo, gap_lo - 1.5e3);
      EXPECT_LT(hi, gap_hi + 1.5e3);
    }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace granwave
