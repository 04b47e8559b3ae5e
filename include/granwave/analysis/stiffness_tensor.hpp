#pragma once
// Micro-macro stiffness tensor of a contact network (thesis eq. 4.10, physics.md 8):
// C_abcd = (1/V) sum_c l_c^2 [k_n n_a n_b n_c n_d + k_t n_a (delta_bd - n_b n_d) n_c],
// each contact counted once with its full branch vector. The tangential term sums over
// both tangent directions, which is what eq. 4.10's n_a t_b n_c t_d means for a 3D
// contact with no preferred tangent.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace granwave {

struct StiffnessTensor {
  std::array<double, 81> c{};
  double operator()(int a, int b, int e, int d) const { return c[((a * 3 + b) * 3 + e) * 3 + d]; }
};

// branch [C,3], kn [C], kt [C] as stored under /packing/contacts.
StiffnessTensor stiffness_tensor(std::span<const double> branch, std::span<const double> kn,
                                 std::span<const double> kt, double volume);
// The same with a weight per contact: its share inside the representative volume (e.g.
// 1/2 for a contact between a bulk particle and a boundary particle left out of it).
StiffnessTensor stiffness_tensor(std::span<const double> branch, std::span<const double> kn,
                                 std::span<const double> kt, std::span<const double> weights,
                                 double volume);

// Long-wavelength speeds of an elastic continuum with this tensor and bulk density
// rho_bulk (mass per volume of the packing): V_p along z sqrt(C_zzzz/rho), V_s along z
// (polarised along x) sqrt(C_zxzx/rho), and the same along x: sqrt(C_xxxx/rho),
// sqrt(C_xzxz/rho).
struct ElasticWaveSpeeds {
  double vp_z = 0.0, vs_z = 0.0, vp_x = 0.0, vs_x = 0.0;
};
ElasticWaveSpeeds elastic_wave_speeds(const StiffnessTensor& c, double bulk_density);

// The bulk of a bar of layers (arrays as under /packing and /packing/contacts): the tensor
// over the mobile part only. Fixed particles lie outside the representative volume, so a
// contact weighs 1/2 for each of its particles that is not fixed, and
// V = cross_section x layer_spacing x (number of layers with a mobile particle). The bulk
// density is density x (volume of the mobile spheres) / V. Particle rows are indexed by
// the ids in `pairs`.
struct BulkStiffness {
  StiffnessTensor c;
  ElasticWaveSpeeds speed;
  double bulk_density = 0.0, volume = 0.0;
};
BulkStiffness bulk_stiffness(std::span<const double> radius, std::span<const std::int32_t> layer,
                             std::span<const std::uint8_t> fixed,
                             std::span<const std::int64_t> pairs, std::span<const double> branch,
                             std::span<const double> kn, std::span<const double> kt,
                             double cross_section, double layer_spacing, double density);

}  // namespace granwave
