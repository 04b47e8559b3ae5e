// DEM dispersion ridges on the Bloch branches (thesis Fig. 3.6, validation.md): P (v_z),
// S (v_x; its spins w_y carry R_s at k < 0) and R (w_z, R_p at k < 0) runs for
// k_t/k_n = 0.2 and 1, shortened to 100 layers and 1 ms (the full bar is a disabled case). The 2D
// transform and the ridge are the analysis layer's (dispersion_image, ridge with the default phi =
// 4); the ridge of a branch is taken in its own band of each k column: the frequencies closer to it
// than to any other branch the recorded field can see (non-zero share of that component
// in the branch's eigenvector). Columns count where the band holds at least 1 % of the
// largest band power and the branch frequency spans 10 frequency bins (a 10 % resolution).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "granwave/analysis/dispersion.hpp"
#include "granwave/lattice/dispersion.hpp"
#include "granwave/reports/lattice_model.hpp"
#include "wave_run.hpp"

namespace granwave {
namespace {

// Layers left out at each end: the fixed walls hold modes of their own (flat in k).
constexpr int kEdgeLayers = 10;
constexpr double kPhi = 4.0;

struct BranchCheck {
  int field;  // LayerField index (kVx + d, kWx + d)
  int side;   // +1: k > 0, -1: k < 0
  const char* label;
};

struct RidgeCase {
  const char* input;
  double kt_over_kn;
  std::vector<BranchCheck> checks;
  int layers = 100;
  double duration = 1e-3;
  // First layer of the image (the last is layers - 1 - kEdgeLayers): further from the source
  // wall where a mode of the wall lies in a gap between branches.
  int first_layer = kEdgeLayers;
};

void PrintTo(const RidgeCase& c, std::ostream* os) { *os << c.input; }

// Per-layer signals of several fields over the run.
struct Record {
  double interval = 0.0, layer_spacing = 0.0;
  int layers = 0;
  std::vector<std::vector<double>> samples;  // per field: [T, layers] row-major
};

Record run_fields(const std::string& input, const std::vector<int>& fields,
                  const std::vector<std::string>& overrides) {
  Input in = load_input(test::input_path(input), overrides);
  SerialCommunicator comm;
  Simulation sim(in, comm);
  sim.prepare();
  Record out;
  out.interval = in.output.interval;
  out.layers = sim.packing().n_layers;
  out.layer_spacing = lattice_contact_distance(in) / std::sqrt(2.0);
  out.samples.resize(fields.size());
  auto keep = [&] {
    const Sample s = sim.sample();
    for (std::size_t f = 0; f < fields.size(); ++f)
      for (int l = 0; l < out.layers; ++l) out.samples[f].push_back(s.layer(fields[f], l));
  };
  keep();
  const auto& ts = sim.time_step();
  for (long step = 1; step <= ts.steps; ++step) {
    const bool record = step % ts.steps_per_sample == 0;
    sim.step(record);
    if (record) keep();
  }
  return out;
}

// Linear interpolation of branch b of `d` at k (0 <= k <= last k).
double branch_at(const Dispersion& d, int b, double k, double* share, int component) {
  const double spacing = d.k[1] - d.k[0];
  const std::size_t i = std::min<std::size_t>(std::size_t(k / spacing), d.k.size() - 2);
  const double w = (k - d.k[i]) / spacing;
  *share = d.content[(i * kBranches + b) * 6 + component];
  return (1.0 - w) * d.omega_at(i, b) + w * d.omega_at(i + 1, b);
}

struct RidgeDeviation {
  int columns = 0;
  double rms = 0.0, worst = 0.0;
};

RidgeDeviation compare(const Record& r, std::size_t field, const BranchCheck& check,
                       const Dispersion& bloch, int first_layer) {
  const int component = check.field >= kWx ? 3 + check.field - kWx : check.field - kVx;
  const int target =
      std::find(bloch.labels.begin(), bloch.labels.end(), check.label) - bloch.labels.begin();
  const std::size_t rows = r.samples[field].size() / r.layers;
  const std::size_t columns = r.layers - first_layer - kEdgeLayers;
  std::vector<double> block(rows * columns);
  for (std::size_t t = 0; t < rows; ++t)
    for (std::size_t c = 0; c < columns; ++c)
      block[t * columns + c] = r.samples[field][t * r.layers + first_layer + c];
  DispersionImage image = dispersion_image(block, rows, columns, r.interval, r.layer_spacing);

  // Zero everything outside the target branch's band, column by column.
  std::vector<double> band_power(columns, 0.0), theory(columns, NAN);
  for (std::size_t c = 0; c < columns; ++c) {
    const double k = check.side * 2.0 * M_PI * image.wavenumber[c];
    double lo = 0.0, hi = INFINITY;
    if (k > 0.0 && k <= bloch.k.back()) {
      double share = 0.0;
      const double own = branch_at(bloch, target, k, &share, component);
      theory[c] = own;
      for (int b = 0; b < kBranches; ++b) {
        const double other = branch_at(bloch, b, k, &share, component);
        if (b == target || share < 1e-6 || std::abs(other - own) < 1e-9 * own) continue;
        if (other < own) lo = std::max(lo, 0.5 * (own + other));
        if (other > own) hi = std::min(hi, 0.5 * (own + other));
      }
    }
    for (std::size_t f = 0; f < image.frequency.size(); ++f) {
      const double omega = 2.0 * M_PI * image.frequency[f];
      double& a = image.amplitude[f * columns + c];
      if (std::isnan(theory[c]) || omega < lo || omega > hi) a = 0.0;
      if (omega >= 0.0) band_power[c] += a * a;
    }
  }
  const std::vector<double> ridge_omega = ridge(image, kPhi);
  const double loudest = *std::max_element(band_power.begin(), band_power.end());
  const double resolution = 10.0 * 2.0 * M_PI / (rows * r.interval);
  RidgeDeviation out;
  double sum = 0.0;
  for (std::size_t c = 0; c < columns; ++c) {
    if (std::isnan(theory[c]) || theory[c] < resolution || band_power[c] < 1e-2 * loudest ||
        std::isnan(ridge_omega[c]))
      continue;
    const double relative = (ridge_omega[c] - theory[c]) / theory[c];
    sum += relative * relative;
    out.worst = std::max(out.worst, std::abs(relative));
    ++out.columns;
  }
  out.rms = out.columns > 0 ? std::sqrt(sum / out.columns) : INFINITY;
  return out;
}

class LatticeRidges : public ::testing::TestWithParam<RidgeCase> {};

TEST_P(LatticeRidges, DemRidgesLieOnTheBlochBranches) {
  const RidgeCase c = GetParam();
  const std::vector<std::string> overrides = {"contact.kt=" + std::to_string(c.kt_over_kn * 1e5),
                                              "packing.layers=" + std::to_string(c.layers),
                                              "run.duration=" + std::to_string(c.duration),
                                              "output.progress=false"};
  std::vector<int> fields;
  for (const BranchCheck& b : c.checks) fields.push_back(b.field);
  const Record record = run_fields(c.input, fields, overrides);
  const Input in = load_input(test::input_path(c.input), overrides);
  const BravaisLattice lattice = fcc_square_layers(lattice_contact_distance(in));
  const Vec3 z{0, 0, 1};
  const Dispersion bloch =
      compute_dispersion(lattice.star, lattice_parameters(in), z, zone_edge(lattice, z), 2001);
  for (std::size_t f = 0; f < c.checks.size(); ++f) {
    const BranchCheck& check = c.checks[f];
    const RidgeDeviation d = compare(record, f, check, bloch, c.first_layer);
    std::printf(
        "%d layers, %.2g s, %s, k_t/k_n = %.1f: %s (field %d, k %s 0): %d columns, "
        "RMS %.2f %%, worst %.2f %%\n",
        c.layers, c.duration, c.input, c.kt_over_kn, check.label, check.field,
        check.side > 0 ? ">" : "<", d.columns, 100.0 * d.rms, 100.0 * d.worst);
    EXPECT_GE(d.columns, 15) << check.label;
    EXPECT_LT(d.rms, 0.02) << check.label;
  }
}

std::vector<RidgeCase> cases(int layers, double duration) {
  std::vector<RidgeCase> out;
  for (double ratio : {0.2, 1.0}) {
    out.push_back({"fcc_p_wave.toml", ratio, {{kVx + 2, +1, "P"}}, layers, duration});
    out.push_back(
        {"fcc_s_wave.toml", ratio, {{kVx, +1, "S"}, {kWx + 1, -1, "R_s"}}, layers, duration});
    out.push_back({"fcc_r_wave.toml", ratio, {{kWx + 2, -1, "R_p"}}, layers, duration});
  }
  return out;
}

// Thesis Fig. 4.7: the S wave at k_t/k_n = 2, where R_s carries enough u_x to show in v_x
// at k < 0 (the thesis's "new branch"). The source wall holds a mode at 87.9 kHz, in the
// gap between S (up to 77.7 kHz) and R_s (from 92.0 kHz), decaying by 0.79 per layer: the
// image starts at layer 30, where it has fallen below the R_s waves.
std::vector<RidgeCase> fig47_cases(int layers, double duration) {
  return {{"fcc_s_wave.toml",
           2.0,
           {{kVx, +1, "S"}, {kVx, -1, "R_s"}, {kWx + 1, -1, "R_s"}},
           layers,
           duration,
           30}};
}

INSTANTIATE_TEST_SUITE_P(Fig36, LatticeRidges, ::testing::ValuesIn(cases(100, 1e-3)));
INSTANTIATE_TEST_SUITE_P(Fig47, LatticeRidges, ::testing::ValuesIn(fig47_cases(140, 1e-3)));
// The full reference bar (200 layers, 1.5 ms), for docs/validation.md:
// test_physics --gtest_also_run_disabled_tests --gtest_filter='DISABLED_Fig36Full*'
INSTANTIATE_TEST_SUITE_P(DISABLED_Fig36Full, LatticeRidges,
                         ::testing::ValuesIn(cases(200, 1.5e-3)));
INSTANTIATE_TEST_SUITE_P(DISABLED_Fig47Full, LatticeRidges,
                         ::testing::ValuesIn(fig47_cases(200, 1.5e-3)));

}  // namespace
}  // namespace granwave
