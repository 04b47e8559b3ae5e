#include "granwave/integrate/force_pass.hpp"

#include "granwave/contact/pair_kernel.hpp"

namespace granwave {

void ContactRecord::resize(std::size_t n) {
  energy.assign(n, 0.0);
  for (auto& m : moment) m.assign(n, 0.0);
  contacts.assign(n, 0);
}

namespace {

template <class Law, bool kRecord>
ForcePassStats force_pass(const Law& law, double dt, ParticleStore& p, ContactList& list,
                          ContactRecord* record) {
  ForcePassStats stats;
  constexpr int kHistory = Law::history_size;
  const std::size_t n = p.n_local();
  const auto &rx = p.r[0], &ry = p.r[1], &rz = p.r[2];
  const auto &vx = p.v[0], &vy = p.v[1], &vz = p.v[2];
  const auto &wx = p.w[0], &wy = p.w[1], &wz = p.w[2];
  for (std::size_t i = 0; i < n; ++i) {
    double force[3] = {0.0, 0.0, 0.0}, torque[3] = {0.0, 0.0, 0.0};
    double energy = 0.0, moment[6] = {0, 0, 0, 0, 0, 0};
    std::int32_t touching = 0;
    const GlobalId id_i = p.id[i];
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const std::size_t j = list.partner[k];
      const bool i_is_lo = id_i < list.partner_id[k];
      const std::size_t lo = i_is_lo ? i : j, hi = i_is_lo ? j : i;
      PairInput in{{(rx[lo] - rx[hi]) + list.shift[0][k], (ry[lo] - ry[hi]) + list.shift[1][k],
                    (rz[lo] - rz[hi]) + list.shift[2][k]},
                   p.radius[lo],
                   p.radius[hi],
                   {vx[lo], vy[lo], vz[lo]},
                   {vx[hi], vy[hi], vz[hi]},
                   {wx[lo], wy[lo], wz[lo]},
                   {wx[hi], wy[hi], wz[hi]}};
      const PairOutput c = evaluate_pair(law, in, list.history.data() + k * kHistory, dt);
      stats.state_changes += (c.touching ? 1 : 0) != list.touching[k];
      list.touching[k] = c.touching ? 1 : 0;
      if (!c.touching) continue;
      const double sign = i_is_lo ? 1.0 : -1.0;
      const double lever = i_is_lo ? c.lever_lo : c.lever_hi;
      double t[3];
      contact_torque(c, lever, t);
      for (int d = 0; d < 3; ++d) {
        force[d] += sign * c.force[d];
        torque[d] += t[d];
      }
      if constexpr (kRecord) {
        ++touching;
        energy += 0.5 * c.energy;
        // Branch to the contact point is -a' n (own frame), force sign * f: the product
        // is the same expression for both partners.
        const double* nn = c.normal;
        const double* f = c.force;
        moment[0] += -lever * nn[0] * f[0];
        moment[1] += -lever * nn[1] * f[1];
        moment[2] += -lever * nn[2] * f[2];
        moment[3] += -lever * nn[0] * f[2];
        moment[4] += -lever * nn[1] * f[2];
        moment[5] += -lever * nn[0] * f[1];
      }
    }
    for (int d = 0; d < 3; ++d) {
      p.f[d][i] = force[d];
      p.t[d][i] = torque[d];
    }
    if constexpr (kRecord) {
      record->energy[i] = energy;
      record->contacts[i] = touching;
      for (int m = 0; m < 6; ++m) record->moment[m][i] = moment[m];
    }
  }
  return stats;
}

void apply_background_damping(const BackgroundDamping& damping, ParticleStore& p) {
  if (damping.gamma_b == 0.0 && damping.gamma_br == 0.0) return;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    const double rotational = damping.gamma_br * p.radius[i] * p.radius[i];
    for (int d = 0; d < 3; ++d) {
      p.f[d][i] -= damping.gamma_b * p.v[d][i];
      p.t[d][i] -= rotational * p.w[d][i];
    }
  }
}

}  // namespace

ForcePassStats compute_forces(const AnyContactLaw& law, const BackgroundDamping& damping, double dt,
                              ParticleStore& particles, ContactList& contacts,
                              ContactRecord* record) {
  if (record) record->resize(particles.n_local());
  const ForcePassStats stats = std::visit(
      [&](const auto& l) {
        return record
                   ? force_pass<std::decay_t<decltype(l)>, true>(l, dt, particles, contacts, record)
                   : force_pass<std::decay_t<decltype(l)>, false>(l, dt, particles, contacts,
                                                                  nullptr);
      },
      law);
  apply_background_damping(damping, particles);
  return stats;
}

}  // namespace granwave
