#include "granwave/analysis/time_of_flight.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace granwave {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// First time |s| reaches `level`, linearly interpolated, from sample 0 on.
double first_reaching(std::span<const double> s, double dt, double level) {
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (std::abs(s[k]) < level) continue;
    if (k == 0) return 0.0;
    const double a = std::abs(s[k - 1]), b = std::abs(s[k]);
    return (static_cast<double>(k - 1) + (level - a) / (b - a)) * dt;
  }
  return kNaN;
}

}  // namespace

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

Arrival arrival_of(std::span<const double> s, double dt, double threshold) {
  Arrival out{kNaN, kNaN, kNaN, kNaN, kNaN};
  const std::optional<double> peak = first_lobe_time(s, dt, threshold);
  if (!peak) return out;
  out.peak_time = *peak;
  // The value at the lobe: the sample nearest to the refined time (parabola vertex value
  // would need the same three samples; the nearest sample is within dt/2 of it).
  const auto k = static_cast<std::size_t>(std::lround(*peak / dt));
  std::size_t top = std::min(k, s.size() - 1);
  // Keep the larger |value| of the neighbours the vertex lies between.
  if (top + 1 < s.size() && std::abs(s[top + 1]) > std::abs(s[top])) ++top;
  if (top > 0 && std::abs(s[top - 1]) > std::abs(s[top])) --top;
  out.peak_value = s[top];
  const double amplitude = std::abs(out.peak_value);
  out.time_5 = first_reaching(s, dt, 0.05 * amplitude);
  out.time_10 = first_reaching(s, dt, 0.10 * amplitude);
  const double polarity = out.peak_value > 0.0 ? 1.0 : -1.0;
  for (std::size_t j = top + 1; j < s.size(); ++j) {
    if (polarity * s[j] > 0.0) continue;
    const double a = s[j - 1], b = s[j];
    out.zero_time = (static_cast<double>(j - 1) + a / (a - b)) * dt;
    break;
  }
  return out;
}

LineFit fit_line(std::span<const double> x, std::span<const double> y) {
  const std::vector<double> ones(x.size(), 1.0);
  return fit_line_weighted(x, y, ones);
}

LineFit fit_line_weighted(std::span<const double> x, std::span<const double> y,
                          std::span<const double> w) {
  if (x.size() != y.size() || x.size() != w.size() || x.size() < 2)
    throw std::invalid_argument("fit_line: bad sizes");
  double sw = 0.0, mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sw += w[i];
    mx += w[i] * x[i];
    my += w[i] * y[i];
  }
  mx /= sw;
  my /= sw;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += w[i] * (x[i] - mx) * (x[i] - mx);
    sxy += w[i] * (x[i] - mx) * (y[i] - my);
  }
  LineFit fit;
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  double r2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - (fit.slope * x[i] + fit.intercept);
    r2 += w[i] * r * r;
  }
  fit.rms_residual = std::sqrt(r2 / sw);
  return fit;
}

FlightSpeeds flight_speeds(std::span<const Arrival> arrivals, std::span<const double> z) {
  if (arrivals.size() != z.size()) throw std::invalid_argument("flight_speeds: bad sizes");
  auto speed = [&](double Arrival::*member) {
    std::vector<double> t, zz;
    for (std::size_t i = 0; i < arrivals.size(); ++i) {
      const double time = arrivals[i].*member;
      if (std::isnan(time)) continue;
      t.push_back(time);
      zz.push_back(z[i]);
    }
    return t.size() < 2 ? kNaN : fit_line(t, zz).slope;
  };
  return {speed(&Arrival::peak_time), speed(&Arrival::time_5), speed(&Arrival::time_10),
          speed(&Arrival::zero_time)};
}

std::vector<double> local_speeds(std::span<const double> peak_times, std::span<const double> z) {
  if (peak_times.size() != z.size()) throw std::invalid_argument("local_speeds: bad sizes");
  constexpr double kWeights[5] = {1.0, 2.0, 3.0, 2.0, 1.0};
  const long n = static_cast<long>(z.size());
  std::vector<double> out(z.size(), kNaN);
  for (long i = 0; i < n; ++i) {
    std::vector<double> t, zz, w;
    for (long d = -2; d <= 2; ++d) {
      const long j = i + d;
      if (j < 0 || j >= n || std::isnan(peak_times[j])) continue;
      t.push_back(peak_times[j]);
      zz.push_back(z[j]);
      w.push_back(kWeights[d + 2]);
    }
    if (t.size() >= 3) out[i] = fit_line_weighted(t, zz, w).slope;
  }
  return out;
}

double wavelength_from_speed(double speed, double speed_k0, double layer_spacing) {
  if (!(speed > 0.0) || !(speed < speed_k0)) return kNaN;
  const double k = 2.0 / layer_spacing * std::acos(speed / speed_k0);
  return 2.0 * std::numbers::pi / k;
}

}  // namespace granwave
