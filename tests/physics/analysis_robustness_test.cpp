// granwave analyze on the two runs whose sine fit used to fail (issue 18): the thesis's
// own observable, sigma_zz of a held layer shift, must give the P branch's omega0; the S
// wave at k_t/k_n = 2, whose Bloch branch is not a sine, must be refused with the reason
// and without a NaN in the summary. 100-layer bars for 1 ms keep the runs short.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "analysis_run.hpp"
#include "granwave/lattice/dispersion.hpp"
#include "granwave/reports/lattice_model.hpp"

namespace granwave {
namespace {

const std::vector<std::string> kShortBar{"packing.layers=100", "run.duration=1e-3"};

std::vector<std::string> with(std::vector<std::string> sets, const std::vector<std::string>& more) {
  sets.insert(sets.end(), more.begin(), more.end());
  return sets;
}

TEST(AnalyzeRobustness, LayerShiftStressGivesThePBranch) {
  const AnalysisReport r =
      test::run_and_analyze("fcc_p_wave.toml",
                            with(kShortBar, {"source.type=\"layer_shift\"", "source.layer=0",
                                             "source.displacement=[0.0, 0.0, 2e-7]"}),
                            {"analysis.field=\"sigma_zz\""});
  ASSERT_EQ(r.field, "sigma_zz");
  const double v = r.stiffness.speed.vp_z;  // the Bloch P slope: no spin couples to P along z
  const double expected = 2 * v / r.layer_spacing;
  std::printf("layer shift, sigma_zz: omega0 %.1f rad/s (2V/l0 %.1f), v(k->0) %.3f m/s\n",
              r.dispersion.omega0, expected, r.dispersion.speed_k0);
  EXPECT_TRUE(r.dispersion.omega0_refusal.empty()) << r.dispersion.omega0_refusal;
  EXPECT_NEAR(r.dispersion.omega0, expected, 0.01 * expected);
  EXPECT_NEAR(r.dispersion.speed_k0, v, 0.01 * v);
  for (const std::string& w : r.warnings) ADD_FAILURE() << w;
  // The stress maximum is slower than v(k->0), so it has a wavelength on the branch.
  int finite = 0, counted = 0;
  for (std::size_t i = 0; i < r.tof.layer.size(); ++i) {
    if (r.tof.layer[i] < r.fit_layers[0] || r.tof.layer[i] > r.fit_layers[1]) continue;
    ++counted;
    if (std::isfinite(r.tof.wavelength[i])) ++finite;
  }
  EXPECT_GT(finite, counted / 2) << finite << " of " << counted;
  // The held layer 0 has no lobe: the damping ratio starts at the first mobile layer.
  EXPECT_EQ(r.damping_source, 1);
  EXPECT_TRUE(std::isfinite(r.damping_ratio)) << r.damping_ratio;
}

TEST(AnalyzeRobustness, SWaveWithStiffTangentialSpringsIsRefusedWithTheReason) {
  const std::vector<std::string> contact{"contact.kt=2e5", "contact.mu_s=0.5", "contact.mu_d=0.5"};
  // The theory first: the Bloch S branch at k_t/k_n = 2 is no sine. At the zone edge it is
  // far above omega0 = 2 v_S / l0 of the sine with its long-wave slope.
  const Input in = load_input(test::input_path("fcc_s_wave.toml"), contact);
  const double s = lattice_contact_distance(in), l0 = s / std::sqrt(2.0);
  const BlochParameters bloch = lattice_parameters(in);
  const BondStar star = fcc_square_layers(s).star;
  const double slope = long_wave_speeds(star, bloch, Vec3{0, 0, 1}).s[0];
  const int points = 201;
  const Dispersion branches = compute_dispersion(star, bloch, Vec3{0, 0, 1}, M_PI / l0, points);
  const int shear = static_cast<int>(
      std::find(branches.labels.begin(), branches.labels.end(), "S") - branches.labels.begin());
  ASSERT_LT(shear, kBranches);
  const double edge = branches.omega_at(points - 1, shear);
  std::printf("Bloch S at k_t/k_n = 2: zone edge %.0f rad/s, sine 2 v_S/l0 %.0f rad/s\n", edge,
              2 * slope / l0);
  ASSERT_GT(edge, 1.2 * 2 * slope / l0);

  const AnalysisReport r = test::run_and_analyze("fcc_s_wave.toml", with(kShortBar, contact));
  ASSERT_EQ(r.field, "v_x");
  std::printf("S, k_t/k_n = 2: %s\n", r.dispersion.omega0_refusal.c_str());
  EXPECT_TRUE(std::isnan(r.dispersion.omega0));
  EXPECT_TRUE(std::isnan(r.dispersion.speed_k0));
  EXPECT_NE(r.dispersion.omega0_refusal.find("not the sine"), std::string::npos);
  bool warned = false;
  for (const std::string& w : r.warnings) warned = warned || w.starts_with("dispersion: ");
  EXPECT_TRUE(warned);
  const std::string summary = analysis_summary(r);
  const std::size_t line = summary.find("  dispersion: ");
  ASSERT_NE(line, std::string::npos) << summary;
  const std::string dispersion = summary.substr(line, summary.find('\n', line) - line);
  EXPECT_NE(dispersion.find("not reported"), std::string::npos) << dispersion;
  EXPECT_EQ(dispersion.find("nan"), std::string::npos) << dispersion;
  // The rest of the analysis stands: the first lobe still travels near the Bloch slope.
  EXPECT_NEAR(r.tof.speed.peak, slope, 0.03 * slope);
}

}  // namespace
}  // namespace granwave
