#pragma once
// Particle store, structure of arrays. Owned ("local") particles occupy [0, n_local),
// halo copies of other ranks' particles ("ghosts") follow up to size(). Ghosts are
// exact bitwise copies of their owners (never shifted by a periodic image): periodic
// images are resolved per pair by the contact list, so both partners of a contact see
// identical numbers on any decomposition.
#include <array>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

#include "granwave/core/vec3.hpp"

namespace granwave {

using GlobalId = std::int64_t;

// A sphere's mass, written once: builders that sum masses before the store exists (the
// loose packing's momentum over every rank's particles) must get the store's bits.
inline double sphere_mass(double density, double radius) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

struct ParticleSpec {
  GlobalId id = 0;
  std::int32_t layer = 0;
  bool fixed = false;
  double radius = 0.0;
  double density = 0.0;
  Vec3 position;
  Vec3 velocity;
  Vec3 angular_velocity;
};

class ParticleStore {
 public:
  using Column = std::vector<double>;

  std::size_t size() const { return id.size(); }
  std::size_t n_local() const { return n_local_; }
  std::size_t n_ghost() const { return size() - n_local_; }

  // Appends an owned particle; only valid while there are no ghosts.
  void add_local(const ParticleSpec& spec);
  // Drops all ghosts; then add_ghost_from() appends copies.
  void clear_ghosts();
  // Appends a ghost copying every column of particle `source` of store `from`.
  void add_ghost_from(const ParticleStore& from, std::size_t source);
  // Appends an owned particle copying every column of `from`'s particle `source`
  // (migration, restarts); only valid while there are no ghosts.
  void add_local_from(const ParticleStore& from, std::size_t source);
  // Keeps the owned particles with keep[i] != 0, in order; only valid without ghosts.
  void keep_locals(const std::vector<std::uint8_t>& keep);
  // Orders the owned particles by global id (the summation order of the probes);
  // only valid without ghosts.
  void sort_locals_by_id();

  // Every double column, in a fixed order (for packing particles into messages).
  static constexpr int kDoubleColumns = 26;
  std::array<Column*, kDoubleColumns> double_columns();
  std::array<const Column*, kDoubleColumns> double_columns() const;

  // Frees the room that growing the columns one particle at a time left beyond their
  // size (up to as much again as they hold): done once the store has its particles.
  void shrink_to_fit();
  // Room for `capacity` particles in every column, so that appending ghosts after
  // shrink_to_fit() does not double the columns' capacity (a store's worth of memory).
  void reserve(std::size_t capacity);

  // Zeroes force and torque of owned particles.
  void clear_forces();
  // Stores the current positions as the reference for displacements u = r - r0 and
  // zeroes the accumulated rotations.
  void set_reference_state();

  Vec3 position(std::size_t i) const { return {r[0][i], r[1][i], r[2][i]}; }
  Vec3 velocity(std::size_t i) const { return {v[0][i], v[1][i], v[2][i]}; }
  Vec3 angular_velocity(std::size_t i) const { return {w[0][i], w[1][i], w[2][i]}; }
  Vec3 force(std::size_t i) const { return {f[0][i], f[1][i], f[2][i]}; }
  Vec3 torque(std::size_t i) const { return {t[0][i], t[1][i], t[2][i]}; }

  std::vector<GlobalId> id;
  std::vector<std::int32_t> layer;  // initial ("pseudo") layer index
  std::vector<std::uint8_t> fixed;
  Column radius, mass, inertia;
  // Zero for fixed particles, so the integrator needs no branch for them.
  Column inv_mass, inv_inertia;
  std::array<Column, 3> r, v, w;  // position (never wrapped), velocity, angular velocity
  std::array<Column, 3> f, t;     // force, torque
  std::array<Column, 3> r0;       // reference position (at excitation)
  std::array<Column, 3> phi;      // accumulated rotation, integral of w dt
  // Per-particle state that belongs to other objects (the history of each wall contact,
  // integrate/walls.hpp): carried wherever the particle goes, like every column above,
  // but not part of double_columns(), so that a store without walls pays nothing.
  std::vector<Column> attached;
  // Sets the number of attached columns, each zero for the particles already present.
  void set_attached_columns(std::size_t count);

 private:
  std::size_t n_local_ = 0;
};

}  // namespace granwave
