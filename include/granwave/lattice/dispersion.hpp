#pragma once
// Dispersion branches omega(k) of the Bloch problem along one direction, each followed
// continuously from k -> 0 to the end of the path (through crossings, by eigenvector
// overlap), with its polarisation content and a label fixed at long wavelengths:
// P (translation along k), S (translation across k), R_p (spin about k), R_s (spin
// about an axis across k).
#include <array>
#include <string>
#include <vector>

#include "granwave/lattice/bloch_matrix.hpp"

namespace granwave {

inline constexpr int kBranches = 6;

struct Dispersion {
  Vec3 direction;                             // unit vector of k
  std::vector<double> k;                      // [points], 0 .. k_max [rad/m]
  std::vector<double> omega;                  // [points, 6] in branch order [rad/s]; a
                                              // negative lambda = omega^2 gives -sqrt|lambda|
  std::vector<double> content;                // [points, 6, 6]: share of u_x u_y u_z phi_x
                                              // phi_y phi_z in the mode's M-norm (kinetic energy)
  std::array<std::string, kBranches> labels;  // branch order, e.g. P S S R_s R_s R_p
  double omega_at(std::size_t point, int branch) const { return omega[point * kBranches + branch]; }
};

// `points` >= 2 equally spaced k from 0 to k_max along `direction` (any length).
Dispersion compute_dispersion(const BondStar& star, const BlochParameters& p, const Vec3& direction,
                              double k_max, int points);

// Slopes d omega / dk at k -> 0 of the acoustic branches [m/s]: P and the two S, slower
// first.
struct LongWaveSpeeds {
  double p = 0.0;
  std::array<double, 2> s{};
};
LongWaveSpeeds long_wave_speeds(const BondStar& star, const BlochParameters& p,
                                const Vec3& direction);

}  // namespace granwave
