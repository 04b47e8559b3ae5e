#include "granwave/analysis/time_of_flight.hpp"

#include <cmath>
#include <stdexcept>

namespace granwave {

std::optional<double> first_lobe_time(std::span<const double> s, double dt, double threshold) {
  double peak = 0.0;
  for (double x : s) peak = std::max(peak, std::abs(x));
  if (peak == 0.0 || s.size() < 3) return std::nullopt;
  std::size_t k = 0;
  while (k < s.size() && std::abs(s[k]) <= threshold * peak) ++k;
  if (k == s.size()) return std::nullopt;
  const double polarity = s[k] > 0.0 ? 1.0 : -1.0;
  while (k + 1 < s.size() && polarity * s[k + 1] >= polarity * s[k]) ++k;
  if (k == 0 || k + 1 >= s.size()) return k * dt;
  // Vertex of the parabola through (k-1, k, k+1).
  const double a = s[k - 1], b = s[k], c = s[k + 1];
  const double curvature = a - 2.0 * b + c;
  const double offset = curvature != 0.0 ? 0.5 * (a - c) / curvature : 0.0;
  return (static_cast<double>(k) + offset) * dt;
}

LineFit fit_line(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size() || x.size() < 2) throw std::invalid_argument("fit_line: bad sizes");
  const double n = static_cast<double>(x.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  LineFit fit;
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  double r2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - (fit.slope * x[i] + fit.intercept);
    r2 += r * r;
  }
  fit.rms_residual = std::sqrt(r2 / n);
  return fit;
}

}  // namespace granwave
