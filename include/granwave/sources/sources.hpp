#pragma once
// Wave excitation at t = 0 (physics.md section 6).
#include <vector>

#include "granwave/core/particles.hpp"

namespace granwave {

// Gives every mobile particle of `layer` the velocity and angular velocity (P: v_z,
// S: v_x, R: w_z). Returns how many particles were excited.
std::size_t apply_velocity_pulse(ParticleStore& particles, int layer, const Vec3& velocity,
                                 const Vec3& angular_velocity);

// Moves every particle of `layer` by `displacement` (strain-controlled pulse; a fixed
// layer then holds the new position).
std::size_t apply_layer_shift(ParticleStore& particles, int layer, const Vec3& displacement);

// v_z = amplitude * sum_kappa sin(2 pi kappa z_layer / length), z_layer the mean z of the
// particle's layer (periodic bars).
void apply_standing_wave(ParticleStore& particles, const std::vector<double>& layer_z,
                         double z_origin, double length, const std::vector<int>& modes,
                         double amplitude);

}  // namespace granwave
