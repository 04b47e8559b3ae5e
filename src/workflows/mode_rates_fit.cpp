// The transfer-rate fits of `granwave modes` (thesis 5.2.3; see granwave/workflows/modes.hpp):
// on the spectra averaged over the packings, and per packing for the spread.
#include "granwave/analysis/mode_rates.hpp"
#include "granwave/analysis/mode_spectra.hpp"
#include "granwave/workflows/modes.hpp"

namespace granwave {

namespace {

using analysis::FitWindow;
using analysis::TransferRates;

// Early-time fits of mono-chromatic mode `kappa` from early amplitudes [E, B].
struct SetFit {
  TransferRates rates;
  analysis::RateFit unscaled;
};

SetFit fit_set(const std::vector<double>& early_amplitude, const std::vector<double>& early_time,
               int bands, int kappa, FitWindow window) {
  const int samples = static_cast<int>(early_time.size());
  analysis::ModeSpectra spectra;
  spectra.inserted = {kappa};
  spectra.bands = static_cast<std::size_t>(bands);
  spectra.time = early_time;
  spectra.scaled = analysis::scaled_mode_amplitudes(early_amplitude, samples, bands);
  SetFit fit;
  fit.rates = analysis::fit_transfer_rates(spectra, kappa, window);
  // Without eq. 5.4: the breathing of the inserted mode is then part of its decay.
  const double start = early_amplitude[kappa - 1];
  std::vector<double> t, y;
  for (std::size_t s = window.first; s <= window.last; ++s) {
    t.push_back(early_time[s]);
    y.push_back(start > 0.0 ? early_amplitude[s * bands + kappa - 1] / start : 0.0);
  }
  fit.unscaled = analysis::fit_decay_rate(t, y);
  return fit;
}

ModeRates rates_record(const SetFit& fit, int bands) {
  ModeRates r;
  r.decay = fit.rates.decay.rate;
  r.decay_stderr = fit.rates.decay.standard_error;
  r.decay_unscaled = fit.unscaled.rate;
  r.decay_unscaled_stderr = fit.unscaled.standard_error;
  r.sum_into = fit.rates.sum_into;
  r.c_i = fit.rates.c_i.rate;
  r.c_i_stderr = fit.rates.c_i.standard_error;
  r.samples = static_cast<std::int64_t>(fit.rates.decay.samples);
  r.into.assign(bands, 0.0);
  r.into_stderr.assign(bands, 0.0);
  for (std::size_t j = 0; j < fit.rates.into.size() && j < r.into.size(); ++j) {
    r.into[j] = fit.rates.into[j].rate;
    r.into_stderr[j] = fit.rates.into[j].standard_error;
  }
  return r;
}

}  // namespace

void fit_mode_rates(ModeEnsembleRecord& m, const std::vector<ModeRealizationRecord>& all) {
  const FitWindow window{static_cast<std::size_t>(m.fit_first),
                         static_cast<std::size_t>(m.fit_last)};
  std::vector<TransferRates> average;
  std::vector<std::vector<TransferRates>> per(all.size());
  for (std::size_t s = 0; s < m.sets.size(); ++s) {
    ModeSetAverage& a = m.sets[s];
    if (a.inserted.size() != 1) continue;  // a bi-chromatic run's growth has two sources
    const int kappa = a.inserted.front();
    const SetFit fit =
        fit_set(a.fields.front().early_amplitude_mean, m.early_time, m.bands, kappa, window);
    a.has_rates = true;
    a.rates = rates_record(fit, m.bands);
    average.push_back(fit.rates);
    for (std::size_t r = 0; r < all.size(); ++r) {
      const SetFit one = fit_set(all[r].sets[s].fields.front().early_amplitude, m.early_time,
                                 m.bands, kappa, window);
      a.rates_per_realization.push_back(rates_record(one, m.bands));
      per[r].push_back(one.rates);
    }
  }
  if (average.size() < 2) return;  // c_hat needs two mode numbers at least
  const analysis::LinearGrowth growth = analysis::fit_linear_growth(average);
  LinearGrowthRecord& lg = m.linear_growth;
  m.has_linear_growth = true;
  lg.inserted = growth.inserted;
  for (const analysis::RateFit& c : growth.c_i) {
    lg.c_i.push_back(c.rate);
    lg.c_i_stderr.push_back(c.standard_error);
  }
  lg.c_hat = growth.c_hat.rate;
  lg.c_hat_stderr = growth.c_hat.standard_error;
  for (const std::vector<TransferRates>& one : per) {
    const analysis::LinearGrowth g = analysis::fit_linear_growth(one);
    lg.c_hat_per_realization.push_back(g.c_hat.rate);
    lg.c_hat_stderr_per_realization.push_back(g.c_hat.standard_error);
  }
}

}  // namespace granwave
