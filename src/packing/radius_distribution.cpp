#include "granwave/packing/radius_distribution.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "granwave/packing/fcc_bar.hpp"

namespace granwave {

double portable_log(double x) {
  int exponent = 0;
  double mantissa = std::frexp(x, &exponent);  // exact: x = mantissa 2^exponent
  // Centred on 1, |t| <= 0.172 below, so 14 terms of the series reach double precision.
  if (mantissa < std::numbers::sqrt2 / 2.0) {
    mantissa *= 2.0;
    --exponent;
  }
  const double t = (mantissa - 1.0) / (mantissa + 1.0), t2 = t * t;
  constexpr int kTerms = 14;
  double series = 1.0 / (2 * kTerms + 1);
  for (int k = kTerms - 1; k >= 0; --k) series = series * t2 + 1.0 / (2 * k + 1);
  return 2.0 * t * series + exponent * std::numbers::ln2;
}

double NormalDeviates::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u = 0.0, v = 0.0, s = 0.0;
  do {
    u = 2.0 * uniform_unit(engine_()) - 1.0;
    v = 2.0 * uniform_unit(engine_()) - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double scale = std::sqrt(-2.0 * portable_log(s) / s);
  spare_ = v * scale;
  has_spare_ = true;
  return u * scale;
}

double RadiusDistribution::largest() const {
  switch (law) {
    case RadiusLaw::uniform:
      return mean + half_width;
    case RadiusLaw::gaussian:
      return max_radius;
    case RadiusLaw::fixed:
      break;
  }
  return mean;
}

RadiusSampler::RadiusSampler(const RadiusDistribution& distribution, std::uint64_t seed)
    : distribution_(distribution), uniform_engine_(seed), normal_(seed) {
  const RadiusDistribution& d = distribution_;
  if (d.law == RadiusLaw::gaussian &&
      !(d.std_dev > 0.0 && d.min_radius < d.mean && d.mean < d.max_radius))
    throw std::invalid_argument(
        "a truncated normal needs std_dev > 0 and min_radius < mean < max_radius");
}

double RadiusSampler::next() {
  const RadiusDistribution& d = distribution_;
  switch (d.law) {
    case RadiusLaw::uniform:
      return d.mean + d.half_width * (2.0 * uniform_unit(uniform_engine_()) - 1.0);
    case RadiusLaw::gaussian:
      for (;;) {
        const double radius = d.mean + d.std_dev * normal_.next();
        if (radius >= d.min_radius && radius <= d.max_radius) return radius;
      }
    case RadiusLaw::fixed:
      break;
  }
  return d.mean;
}

}  // namespace granwave
