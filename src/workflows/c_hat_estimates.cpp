// c_hat at the thesis's reading and its window dependence (see granwave/workflows/modes.hpp):
// the same spectra as fit_mode_rates, read at single samples or fitted over other windows.
#include <cmath>
#include <cstdio>

#include "granwave/analysis/mode_rates.hpp"
#include "granwave/analysis/mode_spectra.hpp"
#include "granwave/workflows/modes.hpp"

namespace granwave {

namespace {

using analysis::TransferRates;

// The rates of mono-chromatic mode `kappa` from early amplitudes [E, B], read at one
// sample (first == last) or fitted over first..last.
TransferRates rates_of(const std::vector<double>& early_amplitude,
                       const std::vector<double>& early_time, int bands, int kappa,
                       const CHatEstimate& e) {
  analysis::ModeSpectra spectra;
  spectra.inserted = {kappa};
  spectra.bands = static_cast<std::size_t>(bands);
  spectra.time = early_time;
  spectra.scaled =
      analysis::scaled_mode_amplitudes(early_amplitude, static_cast<int>(early_time.size()), bands);
  if (e.reading) return analysis::read_transfer_rates(spectra, kappa, e.first);
  return analysis::fit_transfer_rates(spectra, kappa, {e.first, e.last});
}

void estimate(CHatEstimate& e, const ModeEnsembleRecord& m,
              const std::vector<ModeRealizationRecord>& all) {
  std::vector<TransferRates> average;
  std::vector<std::vector<TransferRates>> per(all.size());
  for (std::size_t s = 0; s < m.sets.size(); ++s) {
    const ModeSetAverage& a = m.sets[s];
    if (a.inserted.size() != 1) continue;
    const int kappa = a.inserted.front();
    average.push_back(
        rates_of(a.fields.front().early_amplitude_mean, m.early_time, m.bands, kappa, e));
    for (std::size_t r = 0; r < all.size(); ++r)
      per[r].push_back(
          rates_of(all[r].sets[s].fields.front().early_amplitude, m.early_time, m.bands, kappa, e));
  }
  const analysis::RateFit fit = analysis::fit_linear_growth(average).c_hat;
  e.c_hat = fit.rate;
  e.c_hat_stderr = fit.standard_error;
  std::vector<double> c;
  for (const std::vector<TransferRates>& one : per)
    c.push_back(analysis::fit_linear_growth(one).c_hat.rate);
  double mean = 0.0, spread = 0.0;
  for (double x : c) mean += x / static_cast<double>(c.size());
  for (double x : c) spread += (x - mean) * (x - mean);
  e.per_packing_mean = c.empty() ? NAN : mean;
  e.per_packing_std = c.size() > 1 ? std::sqrt(spread / static_cast<double>(c.size() - 1)) : NAN;
}

}  // namespace

std::vector<CHatEstimate> c_hat_estimates(const ModeEnsembleRecord& m,
                                          const std::vector<ModeRealizationRecord>& all) {
  std::vector<CHatEstimate> out;
  if (!m.has_linear_growth) return out;
  const std::size_t protocol_first = static_cast<std::size_t>(m.fit_first);
  const std::size_t protocol_last = static_cast<std::size_t>(m.fit_last);
  // The headline first; then readings and fits that show how much the window matters.
  const std::vector<CHatEstimate> wanted = {{true, kThesisReadingStep, kThesisReadingStep},
                                            {true, 5, 5},
                                            {true, 20, 20},
                                            {true, 50, 50},
                                            {false, 1, 10},
                                            {false, 1, 20},
                                            {false, 5, 50},
                                            {false, protocol_first, protocol_last}};
  for (CHatEstimate e : wanted) {
    if (e.last >= m.early_time.size()) continue;
    bool duplicate = false;
    for (const CHatEstimate& o : out)
      duplicate = duplicate || (o.reading == e.reading && o.first == e.first && o.last == e.last);
    if (duplicate) continue;
    estimate(e, m, all);
    out.push_back(e);
  }
  return out;
}

std::string c_hat_estimate_label(const CHatEstimate& e) {
  char b[64];
  if (e.reading)
    std::snprintf(b, sizeof b, "reading at step %zu", e.first);
  else
    std::snprintf(b, sizeof b, "fit over steps %zu..%zu", e.first, e.last);
  return b;
}

}  // namespace granwave
