#pragma once
// Particle radii drawn from a seeded std::mt19937_64: fixed, uniform or a truncated normal.
// Only the engine's bits (which the standard fixes) and IEEE +, -, *, / and sqrt enter a
// draw, so a seed gives the same radii with any compiler and standard library;
// std::normal_distribution and std::log are each library's own and differ between them.
#include <cstdint>
#include <random>

namespace granwave {

// Natural logarithm of a positive finite x from frexp and an atanh series: within a few ulp
// of the exact value and the same bits on every platform, unlike the C library's log.
double portable_log(double x);

// Standard normal deviates by Marsaglia's polar method on the engine's 53-bit uniforms.
// Each accepted pair gives two deviates; the second is returned by the next call.
class NormalDeviates {
 public:
  explicit NormalDeviates(std::uint64_t seed) : engine_(seed) {}
  double next();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

enum class RadiusLaw { fixed, uniform, gaussian };

struct RadiusDistribution {
  RadiusLaw law = RadiusLaw::fixed;
  double mean = 1.0e-3;     // the fixed radius, the centre of uniform, the normal's mean
  double half_width = 0.0;  // uniform: radii in [mean - half_width, mean + half_width]
  double std_dev = 0.0;     // gaussian: standard deviation of the normal before the cut
  // gaussian: a draw outside [min_radius, max_radius] is drawn again (a truncated normal).
  double min_radius = 0.0, max_radius = 0.0;

  // The largest radius a draw can return.
  double largest() const;
};

// Radii in draw order from one seed. The uniform law takes one engine value per radius,
// as the FCC bar does, so both give the same radii for the same seed.
class RadiusSampler {
 public:
  // Throws std::invalid_argument for a gaussian law without std_dev > 0 and
  // min_radius < mean < max_radius.
  RadiusSampler(const RadiusDistribution& distribution, std::uint64_t seed);
  double next();

 private:
  RadiusDistribution distribution_;
  std::mt19937_64 uniform_engine_;
  NormalDeviates normal_;
};

}  // namespace granwave
