#include "granwave/simulation/packing_state.hpp"

namespace granwave {

namespace {

// The record's [N] and [N,3] arrays in ParticleStore::double_columns() order.
std::vector<const std::vector<double>*> state_arrays(const CheckpointRecord& c) {
  return {&c.radius,      &c.mass,     &c.inertia,   &c.inv_mass,
          &c.inv_inertia, &c.position, &c.velocity,  &c.angular_velocity,
          &c.force,       &c.torque,   &c.position0, &c.rotation};
}

}  // namespace

ParticleStore particles_from_state(const CheckpointRecord& c) {
  const std::size_t n = c.id.size();
  ParticleStore p;
  for (std::size_t i = 0; i < n; ++i) {
    ParticleSpec spec;
    spec.id = c.id[i];
    spec.layer = c.layer[i];
    spec.fixed = c.fixed[i] != 0;
    p.add_local(spec);
  }
  const auto arrays = state_arrays(c);
  const auto columns = p.double_columns();
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 5; ++a) (*columns[a])[i] = (*arrays[a])[i];
    for (int a = 5; a < 12; ++a)
      for (int d = 0; d < 3; ++d) (*columns[5 + 3 * (a - 5) + d])[i] = (*arrays[a])[3 * i + d];
  }
  const auto walls = static_cast<std::size_t>(c.wall_history_size);
  if (walls > 0 && c.wall_history.size() == n * walls) {
    p.set_attached_columns(walls);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < walls; ++k) p.attached[k][i] = c.wall_history[i * walls + k];
  }
  p.sort_locals_by_id();
  return p;
}

ContactList contacts_from_state(const CheckpointRecord& c) {
  ContactList saved(c.history_size);
  std::vector<GlobalId> owners;
  for (GlobalId owner : c.owner_id)
    if (owners.empty() || owners.back() != owner) owners.push_back(owner);
  saved.reset(owners);
  saved.reserve(c.owner_id.size());
  const int h = c.history_size;
  std::size_t k = 0;
  for (GlobalId owner : owners) {
    for (; k < c.owner_id.size() && c.owner_id[k] == owner; ++k) {
      saved.add_saved_partner(c.partner_id[k],
                              {c.shift[3 * k], c.shift[3 * k + 1], c.shift[3 * k + 2]},
                              c.touching[k], c.history.data() + k * h);
    }
    saved.close_owner();
  }
  return saved;
}

Packing packing_frame_of(const PackingFileRecord& file) {
  Packing packing;
  packing.box.lo = {file.box_lo[0], file.box_lo[1], file.box_lo[2]};
  packing.box.hi = {file.box_hi[0], file.box_hi[1], file.box_hi[2]};
  packing.box.periodic = file.periodic;
  packing.n_layers = file.n_layers;
  packing.layer_spacing = file.layer_spacing;
  packing.layer_z = file.layer_z;
  return packing;
}

Packing packing_from_file(const PackingFileRecord& file) {
  Packing packing = packing_frame_of(file);
  packing.particles = particles_from_state(file.state);
  return packing;
}

}  // namespace granwave
