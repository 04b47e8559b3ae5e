#include "granwave/probes/layer_probe.hpp"

namespace granwave {

namespace {
constexpr int kLayerFields = 17;
}

Sample LayerProbe::sample(const ParticleStore& p, const ContactRecord& record,
                          std::int64_t entry_state_changes, Communicator& comm) const {
  const int L = n_layers_;
  // Sums per layer plus particle counts, reduced over ranks in one call. Each layer sits
  // on whole on one rank, the others add exact zeros, so the result does not depend on
  // the decomposition.
  std::vector<double> sums((kLayerFields + 1) * L, 0.0);
  auto at = [&](int field, int l) -> double& { return sums[field * L + l]; };
  std::int64_t counters[4] = {0, 0, 0, entry_state_changes};  // touching, mobile, mobile touching
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    const int l = p.layer[i];
    for (int d = 0; d < 3; ++d) {
      at(kUx + d, l) += p.r[d][i] - p.r0[d][i];
      at(kVx + d, l) += p.v[d][i];
      at(kWx + d, l) += p.w[d][i];
    }
    const double v2 = p.v[0][i] * p.v[0][i] + p.v[1][i] * p.v[1][i] + p.v[2][i] * p.v[2][i];
    const double w2 = p.w[0][i] * p.w[0][i] + p.w[1][i] * p.w[1][i] + p.w[2][i] * p.w[2][i];
    at(kEkin, l) += 0.5 * p.mass[i] * v2 + 0.5 * p.inertia[i] * w2;
    at(kEpot, l) += record.energy[i];
    for (int m = 0; m < 6; ++m) at(kSigmaXX + m, l) += record.moment[m][i];
    at(kLayerFields, l) += 1.0;
    counters[0] += record.contacts[i];
    if (!p.fixed[i]) {
      counters[1] += 1;
      counters[2] += record.contacts[i];
    }
  }
  comm.sum_all(sums);
  comm.sum_all(std::span<std::int64_t>(counters, 4));

  Sample s;
  s.n_layers = L;
  s.layers.assign(kLayerFields * L, 0.0);
  double ekin = 0.0, epot = 0.0;
  for (int l = 0; l < L; ++l) {
    const double count = at(kLayerFields, l);
    const double inv_count = count > 0.0 ? 1.0 / count : 0.0;
    for (int f = kUx; f < kEkin; ++f) s.layers[f * L + l] = at(f, l) * inv_count;
    s.layers[kEkin * L + l] = at(kEkin, l);
    s.layers[kEpot * L + l] = at(kEpot, l);
    for (int m = 0; m < 6; ++m) s.layers[(kSigmaXX + m) * L + l] = at(kSigmaXX + m, l) / volume_;
    ekin += at(kEkin, l);
    epot += at(kEpot, l);
  }
  const double coordination =
      counters[1] > 0 ? static_cast<double>(counters[2]) / static_cast<double>(counters[1]) : 0.0;
  s.globals = {ekin, epot, coordination, static_cast<double>(counters[0] / 2),
               static_cast<double>(counters[3] / 2)};
  return s;
}

}  // namespace granwave
