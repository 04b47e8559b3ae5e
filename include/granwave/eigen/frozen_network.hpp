#pragma once
// The frozen contact network of a packing (physics.md section 9): every touching pair
// becomes a two-sided linear spring, k_n n n (+ k_t (I - n n) and the rotational coupling
// when the particles rotate), the fixed particles are removed and the free ones numbered
// by (pseudo-layer, global id), so that a z-slab of whole layers owns a contiguous range
// of rows whatever the number of ranks. No PETSc here: the rows are plain numbers that the
// distributed assembly (granwave/eigen/petsc_system.hpp) only copies.
#include <cstdint>
#include <vector>

#include "granwave/contact/parts.hpp"
#include "granwave/core/contact_list.hpp"
#include "granwave/packing/fcc_bar.hpp"

namespace granwave {

struct SpringModel {
  double kn = 0.0;
  double kt = 0.0;         // tangential spring; 0 = central springs only
  bool rotations = false;  // 6 DOFs per particle (translations, then rotations)
  LeverArm lever_arm = LeverArm::contact_point;  // as the contact law's (contact.lever_arm)
  int block_size() const { return rotations ? 6 : 3; }
};

struct FrozenNetwork {
  SpringModel model;
  Box box;
  // Free particles in (layer, id) order: block b is store particle block_particle[b].
  std::vector<std::size_t> block_particle;
  std::vector<std::int64_t> particle_block;  // per store particle, -1 if fixed
  std::vector<std::int32_t> block_layer;
  std::vector<double> block_mass, block_inertia;
  std::vector<Vec3> block_position;
  ContactList contacts;  // the touching pairs of every store particle, both sides
  ParticleStore particles;
  std::int64_t n_contacts = 0;  // touching pairs, each counted once

  std::int64_t n_blocks() const { return static_cast<std::int64_t>(block_particle.size()); }
  std::int64_t n_dofs() const { return n_blocks() * model.block_size(); }
};

// Finds the touching pairs (overlap > 0) with the neighbour search; the packing must hold
// every particle (a serial store, as every rank builds it before distributing).
FrozenNetwork freeze_network(const Packing& packing, const SpringModel& model);

// bs x bs blocks of the stiffness of one contact seen from particle i (normal n from the
// partner j to i, lever arms arm_i = a_i - delta/2 or a_i (SpringModel::lever_arm), arm_j): the
// diagonal block K_ii and the coupling block K_ij, row-major.
struct ContactBlocks {
  std::vector<double> self, partner;
};
ContactBlocks contact_blocks(const SpringModel& model, const Vec3& n, double arm_i, double arm_j);

// Block rows [first_block, end_block) of K in block CSR: columns increasing, diagonal
// included, the contacts of a row summed in the contact list's (partner id) order, so the
// numbers do not depend on which rank assembles them.
struct BlockRows {
  int block_size = 3;
  std::int64_t first_block = 0;
  std::vector<std::int64_t> offset{0};  // [rows + 1]
  std::vector<std::int64_t> column;     // block columns
  std::vector<double> values;           // [entries * bs * bs]
  std::int64_t rows() const { return static_cast<std::int64_t>(offset.size()) - 1; }
};
BlockRows stiffness_rows(const FrozenNetwork& network, std::int64_t first_block,
                         std::int64_t end_block);

// The contiguous block range [first, end) of `rank` out of `ranks`: whole layers, balanced
// by the number of free particles (the dynamics' slab decomposition).
struct BlockRange {
  std::int64_t first = 0, end = 0;
};
BlockRange slab_block_range(const FrozenNetwork& network, const Packing& packing, int rank,
                            int ranks);

// Dense K (n_dofs x n_dofs, row-major) for small systems: tests and the LAPACK baseline.
std::vector<double> dense_stiffness(const FrozenNetwork& network);
// Diagonal of M: the mass for translations, the moment of inertia for rotations.
std::vector<double> mass_diagonal(const FrozenNetwork& network);

}  // namespace granwave
