#include "granwave/probes/layer_probe.hpp"

namespace granwave {

namespace {
constexpr int kLayerFields = 17;
constexpr int kCount = kLayerFields;  // last column of a row: 1 per particle
constexpr int kRowWidth = kLayerFields + 1;
}  // namespace

Sample LayerProbe::sample(const ParticleStore& p, const ContactRecord& record,
                          std::int64_t entry_state_changes, Communicator& comm) const {
  const int L = n_layers_;
  const std::size_t n = p.n_local();
  // One row of contributions per particle; the communicator sums them per layer in id
  // order, so the signals are the same bits on any decomposition.
  std::vector<double>& rows = rows_;
  rows.resize(n * kRowWidth);
  std::int64_t counters[4] = {0, 0, 0, entry_state_changes};  // touching, mobile, mobile touching
  for (std::size_t i = 0; i < n; ++i) {
    double* row = rows.data() + i * kRowWidth;
    for (int d = 0; d < 3; ++d) {
      row[kUx + d] = p.r[d][i] - p.r0[d][i];
      row[kVx + d] = p.v[d][i];
      row[kWx + d] = p.w[d][i];
    }
    const double v2 = p.v[0][i] * p.v[0][i] + p.v[1][i] * p.v[1][i] + p.v[2][i] * p.v[2][i];
    const double w2 = p.w[0][i] * p.w[0][i] + p.w[1][i] * p.w[1][i] + p.w[2][i] * p.w[2][i];
    row[kEkin] = 0.5 * p.mass[i] * v2 + 0.5 * p.inertia[i] * w2;
    row[kEpot] = record.energy[i];
    for (int m = 0; m < 6; ++m) row[kSigmaXX + m] = record.moment[m][i];
    row[kCount] = 1.0;
    counters[0] += record.contacts[i];
    if (!p.fixed[i]) {
      counters[1] += 1;
      counters[2] += record.contacts[i];
    }
  }
  const std::vector<double> sums =
      comm.layer_sums(rows, kRowWidth, std::span(p.layer.data(), n), std::span(p.id.data(), n), L);
  comm.sum_all(std::span<std::int64_t>(counters, 4));

  Sample s;
  s.n_layers = L;
  s.layers.assign(kLayerFields * L, 0.0);
  double ekin = 0.0, epot = 0.0;
  for (int l = 0; l < L; ++l) {
    const double* sum = sums.data() + static_cast<std::size_t>(l) * kRowWidth;
    const double inv_count = sum[kCount] > 0.0 ? 1.0 / sum[kCount] : 0.0;
    for (int f = kUx; f < kEkin; ++f) s.layers[f * L + l] = sum[f] * inv_count;
    s.layers[kEkin * L + l] = sum[kEkin];
    s.layers[kEpot * L + l] = sum[kEpot];
    for (int m = 0; m < 6; ++m) s.layers[(kSigmaXX + m) * L + l] = sum[kSigmaXX + m] / volume_;
    ekin += sum[kEkin];
    epot += sum[kEpot];
  }
  const double coordination =
      counters[1] > 0 ? static_cast<double>(counters[2]) / static_cast<double>(counters[1]) : 0.0;
  s.globals = {ekin, epot, coordination, static_cast<double>(counters[0] / 2),
               static_cast<double>(counters[3] / 2)};
  return s;
}

}  // namespace granwave
