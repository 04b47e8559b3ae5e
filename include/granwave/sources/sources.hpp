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

// Standing waves in a bar periodic along z (physics.md 6; thesis 5.2.3): every mobile
// particle gets v_z = amplitude * sum_kappa sin(2 pi kappa (z_layer - z_origin) / length),
// z_layer = layer_z[its layer], the mean z of its layer (so all particles of a layer move
// together), z_origin the bottom of the periodic box, half a layer spacing below the
// centre of layer 0. Over the layers of the regular bar the profile is then exactly mode
// kappa with amplitude `amplitude` for any kappa, and for the shortest wave (kappa = L/2,
// two layers) every layer centre is a maximum or a minimum (+-amplitude): measured from
// layer 0's centre instead, that mode would vanish. Other components are not touched.
void apply_standing_wave(ParticleStore& particles, const std::vector<double>& layer_z,
                         double z_origin, double length, const std::vector<int>& modes,
                         double amplitude);

}  // namespace granwave
