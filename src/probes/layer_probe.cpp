#include "granwave/probes/layer_probe.hpp"

#include <algorithm>

#include "granwave/core/exact_sum.hpp"

namespace granwave {

namespace {
constexpr int kLayerFields = 17;
constexpr int kCount = kLayerFields;  // last column of a row: 1 per particle
constexpr int kRowWidth = kLayerFields + 1;
// The sample's integer reduction: touching, mobile, mobile touching, entry changes, then
// the words of the exact E_kin and E_pot sums, then the caller's counters.
constexpr int kCounters = 4;
constexpr int kEkinWords = kCounters, kEpotWords = kEkinWords + ExactSum::kWords;
constexpr int kReduced = kEpotWords + ExactSum::kWords;

double round_words(const std::int64_t* words) {
  ExactSum sum;
  std::copy(words, words + ExactSum::kWords, sum.words().begin());
  return sum.round();
}
}  // namespace

const Sample& LayerProbe::sample(const ParticleStore& p, const ContactRecord& record,
                                 std::int64_t entry_state_changes, Communicator& comm,
                                 std::span<std::int64_t> also_sum) {
  const std::size_t n = p.n_local();
  // One row of contributions per particle; the communicator sums them per layer in id
  // order, so the signals are the same bits on any decomposition.
  std::vector<double>& rows = rows_;
  rows.resize(n * kRowWidth);
  std::int64_t counters[kCounters] = {0, 0, 0, entry_state_changes};
  ExactSum ekin, epot;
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
    ekin.add(row[kEkin]);
    epot.add(row[kEpot]);
    for (int m = 0; m < 6; ++m) row[kSigmaXX + m] = record.moment[m][i];
    row[kCount] = 1.0;
    counters[0] += record.contacts[i];
    if (!p.fixed[i]) {
      counters[1] += 1;
      counters[2] += record.contacts[i];
    }
  }
  ekin.normalize();
  epot.normalize();
  reduction_.resize(kReduced + also_sum.size());
  std::copy(counters, counters + kCounters, reduction_.begin());
  std::copy(ekin.words().begin(), ekin.words().end(), reduction_.begin() + kEkinWords);
  std::copy(epot.words().begin(), epot.words().end(), reduction_.begin() + kEpotWords);
  std::copy(also_sum.begin(), also_sum.end(), reduction_.begin() + kReduced);
  reducer_.home_layer_sums(comm, rows, kRowWidth, std::span(p.layer.data(), n),
                           std::span(p.id.data(), n), n_layers_, reduction_, sums_);
  std::copy(reduction_.begin() + kReduced, reduction_.end(), also_sum.begin());

  Sample& s = sample_;
  s.n_layers = n_layers_;
  s.held = home_layers(comm, n_layers_);
  const int count = s.held.count();
  s.layers.resize(static_cast<std::size_t>(kLayerFields) * count);
  for (int k = 0; k < count; ++k) {
    const double* sum = sums_.data() + static_cast<std::size_t>(k) * kRowWidth;
    const double inv_count = sum[kCount] > 0.0 ? 1.0 / sum[kCount] : 0.0;
    for (int f = kUx; f < kEkin; ++f) s.layers[f * count + k] = sum[f] * inv_count;
    s.layers[kEkin * count + k] = sum[kEkin];
    s.layers[kEpot * count + k] = sum[kEpot];
    for (int m = 0; m < 6; ++m) s.layers[(kSigmaXX + m) * count + k] = sum[kSigmaXX + m] / volume_;
  }
  const std::int64_t* reduced = reduction_.data();
  const double coordination =
      reduced[1] > 0 ? static_cast<double>(reduced[2]) / static_cast<double>(reduced[1]) : 0.0;
  s.globals.resize(5);
  s.globals[kGlobalEkin] = round_words(reduced + kEkinWords);
  s.globals[kGlobalEpot] = round_words(reduced + kEpotWords);
  s.globals[kCoordination] = coordination;
  s.globals[kContacts] = static_cast<double>(reduced[0] / 2);
  s.globals[kClapping] = static_cast<double>(reduced[3] / 2);
  return s;
}

const Sample& LayerProbe::gather_to_root(Communicator& comm) {
  Sample& all = gathered_;
  all.n_layers = sample_.n_layers;
  all.globals = sample_.globals;
  reducer_.gather_layers_to_root(comm, sample_.layers, kLayerFields, n_layers_, all.layers);
  all.held = all.layers.empty() ? LayerRange{} : LayerRange{0, n_layers_};
  return all;
}

}  // namespace granwave
