// Averages of `granwave modes` over the packings (see granwave/workflows/modes.hpp).
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "granwave/analysis/ensemble_statistics.hpp"
#include "granwave/analysis/fourier_magnitudes.hpp"
#include "granwave/analysis/mode_spectra.hpp"
#include "granwave/lattice/dispersion.hpp"
#include "granwave/reports/lattice_model.hpp"
#include "granwave/workflows/modes.hpp"

namespace granwave {

namespace {

// Mean and standard error over the realizations of one array of every realization;
// `pick` returns a reference into the realization.
template <class Pick>
MeanAndError over_realizations(const std::vector<ModeRealizationRecord>& all, Pick pick) {
  std::vector<std::span<const double>> series;
  for (const ModeRealizationRecord& r : all) series.emplace_back(pick(r));
  try {
    return mean_and_standard_error(series);
  } catch (const std::invalid_argument&) {
    throw std::runtime_error("mode realizations of different shapes");
  }
}

void check_same_layout(const ModeRealizationRecord& a, const ModeRealizationRecord& b) {
  bool same = a.fields == b.fields && a.layers == b.layers && a.time == b.time &&
              a.early_time == b.early_time && a.sets.size() == b.sets.size();
  for (std::size_t s = 0; same && s < a.sets.size(); ++s)
    same = a.sets[s].inserted == b.sets[s].inserted;
  if (!same)
    throw std::runtime_error("mode realizations " + std::to_string(a.summary.index) + " and " +
                             std::to_string(b.summary.index) +
                             " differ in their sets, fields or sampling");
}

}  // namespace

std::vector<double> lattice_mode_frequencies(const Input& input, int bands, double length) {
  std::vector<double> f(bands, std::numeric_limits<double>::quiet_NaN());
  try {
    const BravaisLattice lattice = lattice_of(input);
    const double k_max = 2.0 * std::numbers::pi * bands / length;
    const Dispersion d = compute_dispersion(lattice.star, lattice_parameters(input, true),
                                            Vec3{0, 0, 1}, k_max, bands + 1);
    for (int b = 0; b < kBranches; ++b) {
      if (d.labels[b] != "P") continue;
      for (int kappa = 1; kappa <= bands; ++kappa)
        f[kappa - 1] = d.omega_at(kappa, b) / (2.0 * std::numbers::pi);
    }
  } catch (const InputError&) {
    // e.g. a Luding contact law or a packing file: no lattice reference
  }
  return f;
}

ModeEnsembleRecord average_mode_realizations(const std::vector<ModeRealizationRecord>& all,
                                             const Input& base) {
  if (all.empty()) throw std::invalid_argument("mode averages need at least one realization");
  const ModeRealizationRecord& first = all.front();
  for (const ModeRealizationRecord& r : all) check_same_layout(first, r);
  ModeEnsembleRecord m;
  m.fields = first.fields;
  m.layers = first.layers;
  m.bands = first.bands;
  m.early_steps = base.modes.early_steps;
  m.fit_first = base.modes.fit_first;
  m.fit_last = base.modes.fit_last;
  m.dt = first.dt;
  m.interval = first.interval;
  m.layer_spacing = first.layer_spacing;
  m.length = first.length;
  m.early_time = first.early_time;
  m.time = first.time;
  const int early = static_cast<int>(m.early_time.size()),
            samples = static_cast<int>(m.time.size());
  m.frequency = signal_frequencies(samples, m.interval);
  m.lattice_frequency = lattice_mode_frequencies(base, m.bands, m.length);
  for (const ModeRealizationRecord& r : all) m.realizations.push_back(r.summary);
  m.superposition.assign(m.fields.size(), std::vector<double>(m.frequency.size() * m.bands, 0.0));
  for (std::size_t s = 0; s < first.sets.size(); ++s) {
    ModeSetAverage& a = m.sets.emplace_back();
    a.inserted = first.sets[s].inserted;
    MeanAndError clapping =
        over_realizations(all, [&](const ModeRealizationRecord& r) -> const std::vector<double>& {
          return r.sets[s].clapping;
        });
    a.clapping_mean = std::move(clapping.mean);
    a.clapping_stderr = std::move(clapping.standard_error);
    for (std::size_t f = 0; f < m.fields.size(); ++f) {
      auto of = [&](std::vector<double> ModeFieldSpectra::*member) {
        return over_realizations(all,
                                 [&](const ModeRealizationRecord& r) -> const std::vector<double>& {
                                   return r.sets[s].fields.at(f).*member;
                                 });
      };
      ModeFieldAverage& x = a.fields.emplace_back();
      MeanAndError e = of(&ModeFieldSpectra::early_amplitude);
      MeanAndError t = of(&ModeFieldSpectra::amplitude);
      MeanAndError i = of(&ModeFieldSpectra::image);
      MeanAndError p = of(&ModeFieldSpectra::inserted_amplitude);
      MeanAndError q = of(&ModeFieldSpectra::inserted_frequency);
      x.early_scaled = analysis::scaled_mode_amplitudes(e.mean, early, m.bands);
      x.scaled = analysis::scaled_mode_amplitudes(t.mean, samples, m.bands);
      x.early_amplitude_mean = std::move(e.mean);
      x.early_amplitude_stderr = std::move(e.standard_error);
      x.amplitude_mean = std::move(t.mean);
      x.amplitude_stderr = std::move(t.standard_error);
      x.image_mean = std::move(i.mean);
      x.image_stderr = std::move(i.standard_error);
      x.inserted_amplitude_mean = std::move(p.mean);
      x.inserted_amplitude_stderr = std::move(p.standard_error);
      x.inserted_frequency_mean = std::move(q.mean);
      x.inserted_frequency_stderr = std::move(q.standard_error);
      if (a.inserted.size() != 1) continue;  // the superposition is over mono-chromatic runs
      for (std::size_t k = 0; k < x.image_mean.size(); ++k)
        m.superposition[f][k] += x.image_mean[k];
    }
  }
  return m;
}

}  // namespace granwave
