// The restart state of a Simulation: to and from the run file's /checkpoint. Each rank's
// rows in id order on the way out (share_sorted), its slab's share on the way in.
#include <utility>

#include "granwave/simulation/gathered_table.hpp"
#include "granwave/simulation/packing_state.hpp"
#include "granwave/simulation/simulation.hpp"

namespace granwave {

namespace {

constexpr int kColumns = ParticleStore::kDoubleColumns;

// The checkpoint's [N] and [N,3] arrays in ParticleStore::double_columns() order.
std::vector<std::vector<double>*> checkpoint_arrays(CheckpointRecord& c) {
  return {&c.radius,      &c.mass,     &c.inertia,   &c.inv_mass,
          &c.inv_inertia, &c.position, &c.velocity,  &c.angular_velocity,
          &c.force,       &c.torque,   &c.position0, &c.rotation};
}

}  // namespace

CheckpointRecord Simulation::checkpoint_record(std::int64_t samples_written,
                                               std::int64_t snapshots_written, bool shared) {
  const ParticleStore& p = packing_.particles;
  const ContactList& list = integrator_.contacts();
  const int h = list.history_size();
  Table particles{3, kColumns, {}, {}}, entries{3, 3 + h, {}, {}};
  const auto columns = p.double_columns();
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    particles.ints.insert(particles.ints.end(), {p.id[i], p.layer[i], p.fixed[i]});
    for (const auto* c : columns) particles.doubles.push_back((*c)[i]);
  }
  for (std::size_t o = 0; o < list.n_owners(); ++o)
    for (std::size_t k = list.begin(o); k < list.end(o); ++k) {
      entries.ints.insert(entries.ints.end(),
                          {list.owner_id[o], list.partner_id[k], list.touching[k]});
      for (int d = 0; d < 3; ++d) entries.doubles.push_back(list.shift[d][k]);
      entries.doubles.insert(entries.doubles.end(), list.history.begin() + k * h,
                             list.history.begin() + (k + 1) * h);
    }
  CheckpointRecord c;
  const Table all_particles = shared ? share_sorted(communicator_, particles, c.particle_rows)
                                     : gather_sorted(communicator_, particles);
  const Table all_entries = shared ? share_sorted(communicator_, entries, c.entry_rows)
                                   : gather_sorted(communicator_, entries);

  c.step = integrator_.steps();
  c.time = time();
  c.samples_written = samples_written;
  c.snapshots_written = snapshots_written;
  c.entry_state_changes = integrator_.entry_state_changes();
  std::vector<std::int64_t> changes{c.entry_state_changes};
  communicator_.sum_all(changes);
  c.entry_state_changes = changes[0];
  const auto arrays = checkpoint_arrays(c);
  for (std::size_t r = 0; r < all_particles.rows(); ++r) {
    c.id.push_back(all_particles.ints[3 * r]);
    c.layer.push_back(static_cast<std::int32_t>(all_particles.ints[3 * r + 1]));
    c.fixed.push_back(static_cast<std::uint8_t>(all_particles.ints[3 * r + 2]));
    const double* row = all_particles.doubles.data() + r * kColumns;
    for (int a = 0; a < 5; ++a) arrays[a]->push_back(row[a]);
    for (int a = 5; a < 12; ++a)
      for (int d = 0; d < 3; ++d) arrays[a]->push_back(row[5 + 3 * (a - 5) + d]);
  }
  c.history_size = h;
  for (std::size_t r = 0; r < all_entries.rows(); ++r) {
    c.owner_id.push_back(all_entries.ints[3 * r]);
    c.partner_id.push_back(all_entries.ints[3 * r + 1]);
    c.touching.push_back(static_cast<std::uint8_t>(all_entries.ints[3 * r + 2]));
    const double* row = all_entries.doubles.data() + r * (3 + h);
    c.shift.insert(c.shift.end(), row, row + 3);
    c.history.insert(c.history.end(), row + 3, row + 3 + h);
  }
  return c;
}

void Simulation::restore(const CheckpointRecord& c) {
  restore(c, count_per_layer(c.layer, packing_.n_layers));
}

void Simulation::restore(const CheckpointRecord& c,
                         const std::vector<std::int64_t>& particles_per_layer) {
  packing_.particles = particles_from_state(c);
  // The saved entries carry the history; the neighbour build matches them by ids.
  ContactList saved = contacts_from_state(c);
  communicator_.distribute(packing_.particles, &saved, packing_.box, packing_.layer_z,
                           particles_per_layer, halo_width());
  // Every owned side counted its entries' changes; the total is what matters.
  const std::int64_t changes = communicator_.rank() == 0 ? c.entry_state_changes : 0;
  // The layer positions were measured on the reference state, which the checkpoint keeps.
  layer_z_ = reference_layer_z();
  integrator_.resume(packing_.particles, std::move(saved), c.step, changes);
}

}  // namespace granwave
