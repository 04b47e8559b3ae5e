#include "granwave/analysis/mode_rates.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace granwave::analysis {

namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

void require_finite(std::span<const double> values, const char* what, const char* where) {
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k]))  // the message is built only when it is needed
      throw std::invalid_argument(std::string(where) + ": " + what + "[" + std::to_string(k) +
                                  "] is not finite");
}

std::vector<double> squares(std::span<const double> t) {
  std::vector<double> x(t.size());
  std::transform(t.begin(), t.end(), x.begin(), [](double v) { return v * v; });
  return x;
}

std::string mode_list(const std::vector<int>& modes) {
  std::string out;
  for (int m : modes) out += (out.empty() ? "" : ", ") + std::to_string(m);
  return out;
}

}  // namespace

RateFit fit_through_origin(std::span<const double> x, std::span<const double> y) {
  require(x.size() == y.size(), "rate fit: " + std::to_string(x.size()) + " abscissae but " +
                                    std::to_string(y.size()) + " values");
  require(x.size() >= 2, "rate fit: needs at least 2 samples, got " + std::to_string(x.size()));
  require_finite(x, "x", "rate fit");
  require_finite(y, "y", "rate fit");
  double sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += x[k] * x[k];
    sxy += x[k] * y[k];
  }
  require(sxx > 0, "rate fit: every abscissa is zero (all samples at t = 0?)");
  RateFit fit;
  fit.rate = sxy / sxx;
  fit.samples = x.size();
  double residuals = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double r = y[k] - fit.rate * x[k];
    residuals += r * r;
  }
  // One parameter fitted, so n - 1 degrees of freedom.
  const double variance = residuals / static_cast<double>(x.size() - 1);
  fit.standard_error = std::sqrt(variance / sxx);
  return fit;
}

RateFit fit_growth_rate(std::span<const double> t, std::span<const double> scaled) {
  require_finite(t, "t", "growth-rate fit");
  return fit_through_origin(squares(t), scaled);
}

RateFit fit_decay_rate(std::span<const double> t, std::span<const double> scaled) {
  require_finite(t, "t", "decay-rate fit");
  std::vector<double> lost(scaled.size());
  std::transform(scaled.begin(), scaled.end(), lost.begin(), [](double a) { return 1.0 - a; });
  return fit_through_origin(squares(t), lost);
}

namespace {

// The checks both ways of taking the rates share: sizes, the inserted mode, the time axis.
void check_spectra(const ModeSpectra& spectra, int inserted, const std::string& where) {
  const std::size_t bands = spectra.bands, samples = spectra.time.size();
  require(bands >= 3, where + "needs at least 3 bands to fit c^i, got " + std::to_string(bands));
  require(spectra.scaled.size() == samples * bands,
          where + "scaled has " + std::to_string(spectra.scaled.size()) + " values, expected " +
              std::to_string(samples) + " samples x " + std::to_string(bands) + " bands");
  require(spectra.inserted.size() == 1 && spectra.inserted[0] == inserted,
          where + "needs a mono-chromatic run inserting mode " + std::to_string(inserted) +
              ", the spectra's inserted modes are {" + mode_list(spectra.inserted) + "}");
  require(inserted >= 1 && static_cast<std::size_t>(inserted) <= bands,
          where + "inserted mode " + std::to_string(inserted) + " is not in 1.." +
              std::to_string(bands));
  require_finite(spectra.time, "time", where.c_str());
  for (std::size_t s = 1; s < samples; ++s)
    require(spectra.time[s] > spectra.time[s - 1],
            where + "time is not increasing at sample " + std::to_string(s));
}

}  // namespace

TransferRates read_transfer_rates(const ModeSpectra& spectra, int inserted, std::size_t sample) {
  const std::string where = "read_transfer_rates: ";
  check_spectra(spectra, inserted, where);
  require(sample >= 1 && sample < spectra.time.size(), where + "sample " + std::to_string(sample) +
                                                           " is not in 1.." +
                                                           std::to_string(spectra.time.size() - 1));
  const std::size_t bands = spectra.bands, own = static_cast<std::size_t>(inserted - 1);
  const double t2 = spectra.time[sample] * spectra.time[sample];
  require(t2 > 0.0, where + "sample " + std::to_string(sample) + " is at t = 0");
  const double* scaled = spectra.scaled.data() + sample * bands;
  TransferRates out;
  out.inserted = inserted;
  out.decay = RateFit{(1.0 - scaled[own]) / t2, 0.0, 1};
  out.into.assign(bands, RateFit{});
  std::vector<double> kappa, rate;
  for (std::size_t band = 0; band < bands; ++band) {
    if (band == own) continue;
    out.into[band] = RateFit{scaled[band] / t2, 0.0, 1};
    out.sum_into += out.into[band].rate;
    kappa.push_back(static_cast<double>(band + 1));
    rate.push_back(out.into[band].rate);
  }
  out.c_i = fit_through_origin(kappa, rate);
  return out;
}

TransferRates fit_transfer_rates(const ModeSpectra& spectra, int inserted, FitWindow window) {
  const std::size_t bands = spectra.bands, samples = spectra.time.size();
  const std::string where = "fit_transfer_rates: ";
  check_spectra(spectra, inserted, where);
  require(window.first <= window.last, where + "window first = " + std::to_string(window.first) +
                                           " is after last = " + std::to_string(window.last));
  require(window.last < samples, where + "window last = " + std::to_string(window.last) +
                                     " is past the last sample (index " +
                                     std::to_string(samples - 1) + ")");

  const std::size_t n = window.last - window.first + 1;
  const std::span<const double> t(spectra.time.data() + window.first, n);
  std::vector<double> column(n);
  auto band_column = [&](std::size_t band) {
    for (std::size_t k = 0; k < n; ++k)
      column[k] = spectra.scaled[(window.first + k) * bands + band];
    return std::span<const double>(column);
  };

  TransferRates out;
  out.inserted = inserted;
  const std::size_t own = static_cast<std::size_t>(inserted - 1);
  out.decay = fit_decay_rate(t, band_column(own));
  out.into.assign(bands, RateFit{});
  std::vector<double> kappa, rate;
  for (std::size_t band = 0; band < bands; ++band) {
    if (band == own) continue;
    out.into[band] = fit_growth_rate(t, band_column(band));
    out.sum_into += out.into[band].rate;
    kappa.push_back(static_cast<double>(band + 1));
    rate.push_back(out.into[band].rate);
  }
  out.c_i = fit_through_origin(kappa, rate);
  return out;
}

LinearGrowth fit_linear_growth(std::span<const TransferRates> rates) {
  require(rates.size() >= 2,
          "fit_linear_growth: needs at least 2 runs, got " + std::to_string(rates.size()));
  LinearGrowth out;
  std::vector<double> kappa, c;
  for (const TransferRates& r : rates) {
    require(r.inserted >= 1, "fit_linear_growth: inserted mode " + std::to_string(r.inserted) +
                                 " is not a mode number >= 1");
    out.inserted.push_back(r.inserted);
    out.c_i.push_back(r.c_i);
    kappa.push_back(static_cast<double>(r.inserted));
    c.push_back(r.c_i.rate);
  }
  out.c_hat = fit_through_origin(kappa, c);
  return out;
}

}  // namespace granwave::analysis
