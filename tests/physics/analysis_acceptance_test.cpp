// granwave analyze on the reference runs against validation.md and the thesis: dispersion
// omega0 and v(k->0), stiffness tensor, spectral ratio (thesis Figs. 2.2 and 2.4) and the
// damping study of Fig. 4.3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis_run.hpp"

namespace granwave {
namespace {

using test::run_and_analyze;
using test::run_to_file;

// One test for everything of the reference P run: ctest runs every test in a process of
// its own, so each test pays for its run.
TEST(AnalyzeReference, PWaveDispersionStiffnessAndSpectralRatio) {
  const AnalysisReport r = run_and_analyze("fcc_p_wave.toml", {});
  const ElasticWaveSpeeds& v = r.stiffness.speed;
  std::printf("P: omega0 %.1f rad/s (2V/l0 %.1f), v(k->0) %.3f, V_pz %.3f, V_sz %.3f m/s\n",
              r.dispersion.omega0, 2 * v.vp_z / r.layer_spacing, r.dispersion.speed_k0, v.vp_z,
              v.vs_z);
  EXPECT_NEAR(r.dispersion.omega0, 2 * v.vp_z / r.layer_spacing,
              0.01 * 2 * v.vp_z / r.layer_spacing);
  EXPECT_NEAR(r.dispersion.speed_k0, v.vp_z, 0.01 * v.vp_z);
  // The validation values use l0 = d/sqrt(2); the bar's own spacing is 0.05 % shorter.
  EXPECT_NEAR(v.vp_z, 218.51, 1e-3 * 218.51);
  EXPECT_NEAR(v.vs_z, 154.51, 1e-3 * 154.51);
  const StiffnessTensor& c = r.stiffness.c;
  EXPECT_NEAR(c(0, 0, 0, 0) / c(2, 2, 2, 2), 1.25, 1e-6);
  EXPECT_NEAR(c(2, 0, 2, 0) / c(1, 0, 1, 0), 2.0, 1e-6);
  EXPECT_NEAR(c(2, 2, 2, 2) / c(2, 0, 2, 0), 2.0, 1e-6);
  EXPECT_NEAR(r.tof.speed.peak, v.vp_z, 0.02 * v.vp_z);

  // The layer ranges derived from the 200-layer bar are the validation's.
  EXPECT_TRUE(r.fit_layers_derived);
  EXPECT_EQ(r.fit_layers[0], 10);
  EXPECT_EQ(r.fit_layers[1], 150);
  // Spectral ratio of the lossless P wave (thesis Fig. 2.2).
  ASSERT_EQ(r.srt_layers[0], 10);
  ASSERT_EQ(r.srt_layers[1], 30);
  ASSERT_GT(r.srt.frequency.size(), 20u);
  std::printf("SRT P: band %.0f..%.0f Hz, v_p(low) %.2f m/s, mean 1/Q %.2e\n",
              r.srt.frequency.front(), r.srt.frequency.back(), r.srt_vp_low, r.srt_inv_q_mean);
  EXPECT_NEAR(r.srt_vp_low, v.vp_z, 0.02 * v.vp_z);
  EXPECT_LT(std::abs(r.srt_inv_q_mean), 0.01);
  // The band reaches the top of the branch, about 49 kHz (thesis: ~50 kHz).
  EXPECT_GT(r.srt.frequency.back(), 45e3);
}

TEST(AnalyzeReference, SWaveDispersion) {
  const AnalysisReport r = run_and_analyze("fcc_s_wave.toml", {});
  ASSERT_EQ(r.field, "v_x");
  const ElasticWaveSpeeds& v = r.stiffness.speed;
  std::printf("S: omega0 %.1f rad/s (2V/l0 %.1f), v(k->0) %.3f, V_sz %.3f m/s\n",
              r.dispersion.omega0, 2 * v.vs_z / r.layer_spacing, r.dispersion.speed_k0, v.vs_z);
  EXPECT_NEAR(r.dispersion.omega0, 2 * v.vs_z / r.layer_spacing,
              0.01 * 2 * v.vs_z / r.layer_spacing);
  EXPECT_NEAR(r.dispersion.speed_k0, v.vs_z, 0.01 * v.vs_z);
  EXPECT_NEAR(r.tof.speed.peak, v.vs_z, 0.02 * v.vs_z);
}

TEST(AnalyzeReference, SpectralRatioOfTheDampedPWave) {
  // 100 layers for 1 ms: the reflection from the far end is not back at layer 30 yet. The
  // receivers of the 200-layer bar, 10 and 30 (the 100-layer bar would derive 5 and 15).
  const AnalysisReport r =
      run_and_analyze("fcc_p_wave_damped.toml", {"packing.layers=100", "run.duration=1e-3"},
                      {"analysis.fit_layers=[10,80]", "analysis.srt_layers=[10,30]"});
  ASSERT_GT(r.srt.frequency.size(), 20u);
  std::printf("SRT damped P: band %.0f..%.0f Hz, mean 1/Q %.3f, Im k %.3g..%.3g rad/m\n",
              r.srt.frequency.front(), r.srt.frequency.back(), r.srt_inv_q_mean, r.srt.im_k.front(),
              r.srt.im_k.back());
  EXPECT_GT(r.srt_inv_q_mean, 0.0);
  for (double q : r.srt.inv_q) EXPECT_GT(q, 0.0);
  for (std::size_t i = 1; i < r.srt.im_k.size(); ++i) EXPECT_GT(r.srt.im_k[i], r.srt.im_k[i - 1]);
  // Damping narrows the band (thesis: ~30 kHz instead of ~50 kHz).
  EXPECT_LT(r.srt.frequency.back(), 40e3);
}

// Thesis Fig. 4.3: the first-peak amplitude falls fastest with ln(gamma_n) where the
// dissipation time t_gamma = m_ij / gamma_n is about twice the contact duration.
TEST(AnalyzeReference, DampingStudyDecaysFastestNearTwoContactTimes) {
  const std::vector<double> gammas{0.0125, 0.025, 0.05, 0.1, 0.2, 0.4, 0.8};
  const int receiver = 11;  // 10 layers from the source
  std::vector<double> amplitude;
  for (double g : gammas) {
    const AnalysisReport r = run_and_analyze(
        "fcc_p_wave.toml",
        {"packing.layers=40", "run.duration=2.5e-4", "contact.gamma_n=" + std::to_string(g)},
        {"analysis.fit_layers=[5,20]", "analysis.srt_layers=[5,20]"});
    const auto it = std::find(r.tof.layer.begin(), r.tof.layer.end(), receiver);
    ASSERT_NE(it, r.tof.layer.end());
    amplitude.push_back(std::abs(r.tof.arrival[it - r.tof.layer.begin()].peak_value));
  }
  std::size_t steepest = 0;
  for (std::size_t i = 0; i + 1 < gammas.size(); ++i)
    if (amplitude[i] - amplitude[i + 1] > amplitude[steepest] - amplitude[steepest + 1])
      steepest = i;
  // Equal steps in ln(gamma): the largest drop marks the steepest slope.
  const double gamma_star = std::sqrt(gammas[steepest] * gammas[steepest + 1]);
  const double mass = 2000.0 * 4.0 / 3.0 * M_PI * 1e-9;
  const double t_gamma = mass / 2 / gamma_star, t_c = 2.03327e-5;
  std::printf("damping: steepest decay between gamma_n = %.4g and %.4g kg/s: t_gamma/t_c = %.2f\n",
              gammas[steepest], gammas[steepest + 1], t_gamma / t_c);
  EXPECT_GT(t_gamma / t_c, 1.0);
  EXPECT_LT(t_gamma / t_c, 4.0);
  for (std::size_t i = 1; i < amplitude.size(); ++i) EXPECT_LT(amplitude[i], amplitude[i - 1]);
}

TEST(AnalyzeReference, BackgroundMotionDoesNotCutTheWindowShort) {
  // Motion at the far end from t = 0 on (as in a packing not quite at rest) would end the
  // automatic window at once; the crossing time at 1.2 x the fastest speed bounds it.
  RunFileContents run =
      run_to_file("fcc_p_wave.toml", {"packing.layers=40", "run.duration=2.5e-4"});
  const AnalysisInput settings =
      load_analysis_settings(run.input_toml, "run.h5", {"analysis.fit_layers=[5,30]"});
  const RunFacts facts = run_facts(run.input_toml, "run.h5");
  const std::size_t field =
      static_cast<std::size_t>(std::find(run.layer_fields.begin(), run.layer_fields.end(), "v_z") -
                               run.layer_fields.begin());
  const AnalysisReport clean = analyze_run(run, "run.h5", facts, settings);
  const std::size_t layers = run.layer_z.size();
  for (std::size_t t = 0; t < run.time.size(); ++t)
    run.layer_data[field][t * layers + layers - 2] += 5e-4 * std::sin(2e4 * run.time[t]);
  const AnalysisReport noisy = analyze_run(run, "run.h5", facts, settings);
  const double crossing = (run.layer_z[layers - 2] - run.layer_z[1]) /
                          (1.2 * noisy.stiffness.speed.vp_x) / noisy.sample_interval;
  std::printf("window: clean %zu samples, with background %zu, bound %.1f\n", clean.window_samples,
              noisy.window_samples, crossing);
  EXPECT_GE(static_cast<double>(noisy.window_samples), std::floor(crossing));
  EXPECT_LE(noisy.window_samples, clean.window_samples);
}

}  // namespace
}  // namespace granwave
