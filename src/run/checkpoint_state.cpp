// The restart state of a Simulation: to and from the run file's /checkpoint.
#include "granwave/run/simulation.hpp"

namespace granwave {

CheckpointRecord Simulation::checkpoint_record(std::int64_t samples_written,
                                               std::int64_t snapshots_written) const {
  const ParticleStore& p = packing_.particles;
  CheckpointRecord c;
  c.step = integrator_.steps();
  c.time = time();
  c.samples_written = samples_written;
  c.snapshots_written = snapshots_written;
  c.entry_state_changes = integrator_.entry_state_changes();
  const std::size_t n = p.n_local();
  c.id.assign(p.id.begin(), p.id.begin() + n);
  c.layer.assign(p.layer.begin(), p.layer.begin() + n);
  c.fixed.assign(p.fixed.begin(), p.fixed.begin() + n);
  auto scalar = [n](const ParticleStore::Column& col) {
    return std::vector<double>(col.begin(), col.begin() + n);
  };
  c.radius = scalar(p.radius);
  c.mass = scalar(p.mass);
  c.inertia = scalar(p.inertia);
  c.inv_mass = scalar(p.inv_mass);
  c.inv_inertia = scalar(p.inv_inertia);
  auto vector = [n](const std::array<ParticleStore::Column, 3>& col) {
    std::vector<double> out(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) out[3 * i + d] = col[d][i];
    return out;
  };
  c.position = vector(p.r);
  c.velocity = vector(p.v);
  c.angular_velocity = vector(p.w);
  c.force = vector(p.f);
  c.torque = vector(p.t);
  c.position0 = vector(p.r0);
  c.rotation = vector(p.phi);

  const ContactList& list = contacts_;
  c.history_size = list.history_size();
  for (std::size_t o = 0; o < list.n_owners(); ++o)
    for (std::size_t k = list.begin(o); k < list.end(o); ++k) {
      c.owner_id.push_back(list.owner_id[o]);
      c.partner_id.push_back(list.partner_id[k]);
      for (int d = 0; d < 3; ++d) c.shift.push_back(list.shift[d][k]);
      c.touching.push_back(list.touching[k]);
      const double* h = list.history.data() + k * list.history_size();
      c.history.insert(c.history.end(), h, h + list.history_size());
    }
  return c;
}

void Simulation::restore(const CheckpointRecord& c) {
  ParticleStore p;
  const std::size_t n = c.id.size();
  for (std::size_t i = 0; i < n; ++i) {
    ParticleSpec spec;
    spec.id = c.id[i];
    spec.layer = c.layer[i];
    spec.fixed = c.fixed[i] != 0;
    p.add_local(spec);
  }
  auto scalar = [n](ParticleStore::Column& col, const std::vector<double>& from) {
    col.assign(from.begin(), from.begin() + n);
  };
  scalar(p.radius, c.radius);
  scalar(p.mass, c.mass);
  scalar(p.inertia, c.inertia);
  scalar(p.inv_mass, c.inv_mass);
  scalar(p.inv_inertia, c.inv_inertia);
  auto vector = [n](std::array<ParticleStore::Column, 3>& col, const std::vector<double>& from) {
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) col[d][i] = from[3 * i + d];
  };
  vector(p.r, c.position);
  vector(p.v, c.velocity);
  vector(p.w, c.angular_velocity);
  vector(p.f, c.force);
  vector(p.t, c.torque);
  vector(p.r0, c.position0);
  vector(p.phi, c.rotation);
  packing_.particles = std::move(p);

  // The saved entries carry the history; the neighbour build below matches them by ids
  // (partner indices are rebuilt).
  ContactList saved(c.history_size);
  std::vector<GlobalId> owners;
  for (std::size_t k = 0; k < c.owner_id.size(); ++k)
    if (owners.empty() || owners.back() != c.owner_id[k]) owners.push_back(c.owner_id[k]);
  saved.reset(owners);
  std::size_t k = 0;
  for (GlobalId owner : owners) {
    for (; k < c.owner_id.size() && c.owner_id[k] == owner; ++k) {
      saved.add_partner(0, c.partner_id[k],
                        {c.shift[3 * k], c.shift[3 * k + 1], c.shift[3 * k + 2]});
      saved.touching.back() = c.touching[k];
      std::copy_n(c.history.begin() + k * c.history_size, c.history_size,
                  saved.history.end() - c.history_size);
    }
    saved.close_owner();
  }
  contacts_ = std::move(saved);
  // The layer positions were measured on the reference state, which the checkpoint keeps.
  layer_z_ = reference_layer_z();
  integrator_.resume(packing_.particles, contacts_, c.step, c.entry_state_changes);
}

}  // namespace granwave
