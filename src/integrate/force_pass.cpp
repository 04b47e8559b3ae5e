#include "granwave/integrate/force_pass.hpp"

#include "granwave/contact/pair_kernel.hpp"

namespace granwave {

void ContactRecord::resize(std::size_t n) {
  energy.assign(n, 0.0);
  for (auto& m : moment) m.assign(n, 0.0);
  contacts.assign(n, 0);
}

namespace {

// Plain pointers, marked restrict: the contact-state bytes written in the loop could
// otherwise alias every column and force the compiler to reload all of them per contact.
struct Columns {
  const double* __restrict rx;
  const double* __restrict ry;
  const double* __restrict rz;
  const double* __restrict vx;
  const double* __restrict vy;
  const double* __restrict vz;
  const double* __restrict wx;
  const double* __restrict wy;
  const double* __restrict wz;
  const double* __restrict radius;
  const std::uint32_t* __restrict begin;
  const std::uint32_t* __restrict partner;
  const double* __restrict sx;
  const double* __restrict sy;
  const double* __restrict sz;
  std::uint8_t* __restrict touching;
  double* __restrict history;
};

template <class Law, bool kRecord>
ForcePassStats force_pass(const Law& law, double dt, ParticleStore& p, ContactList& list,
                          ContactRecord* record) {
  constexpr int kHistory = Law::history_size;
  const std::size_t n = p.n_local();
  const Columns c{p.r[0].data(),         p.r[1].data(),         p.r[2].data(),
                  p.v[0].data(),         p.v[1].data(),         p.v[2].data(),
                  p.w[0].data(),         p.w[1].data(),         p.w[2].data(),
                  p.radius.data(),       list.offset.data(),    list.partner.data(),
                  list.shift[0].data(),  list.shift[1].data(),  list.shift[2].data(),
                  list.touching.data(),  list.history.data()};
  double* __restrict fx = p.f[0].data();
  double* __restrict fy = p.f[1].data();
  double* __restrict fz = p.f[2].data();
  double* __restrict tx = p.t[0].data();
  double* __restrict ty = p.t[1].data();
  double* __restrict tz = p.t[2].data();
  std::int64_t changes = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double force[3] = {0.0, 0.0, 0.0}, torque[3] = {0.0, 0.0, 0.0};
    double energy = 0.0, moment[6] = {0, 0, 0, 0, 0, 0};
    std::int32_t touching = 0;
    const double xi = c.rx[i], yi = c.ry[i], zi = c.rz[i];
    for (std::uint32_t k = c.begin[i], end = c.begin[i + 1]; k < end; ++k) {
      const std::size_t j = c.partner[k];
      const PairInput in{{(xi - c.rx[j]) + c.sx[k], (yi - c.ry[j]) + c.sy[k], (zi - c.rz[j]) + c.sz[k]},
                         c.radius[i],
                         c.radius[j],
                         {c.vx[i], c.vy[i], c.vz[i]},
                         {c.vx[j], c.vy[j], c.vz[j]},
                         {c.wx[i], c.wy[i], c.wz[i]},
                         {c.wx[j], c.wy[j], c.wz[j]}};
      const PairOutput out = evaluate_pair(law, in, c.history + std::size_t{k} * kHistory, dt);
      const std::uint8_t now = out.touching ? 1 : 0;
      changes += now != c.touching[k];
      c.touching[k] = now;
      if (!out.touching) continue;
      const double lever = out.lever_self;
      for (int d = 0; d < 3; ++d) force[d] += out.force[d];
      if constexpr (Law::TangentialType::is_active) {
        double t[3];
        contact_torque(out, lever, t);
        for (int d = 0; d < 3; ++d) torque[d] += t[d];
      }
      if constexpr (kRecord) {
        ++touching;
        energy += 0.5 * out.energy;
        // Branch from the centre to the contact point: -a' n.
        const double* nn = out.normal;
        const double* f = out.force;
        moment[0] += -lever * nn[0] * f[0];
        moment[1] += -lever * nn[1] * f[1];
        moment[2] += -lever * nn[2] * f[2];
        moment[3] += -lever * nn[0] * f[2];
        moment[4] += -lever * nn[1] * f[2];
        moment[5] += -lever * nn[0] * f[1];
      }
    }
    fx[i] = force[0];
    fy[i] = force[1];
    fz[i] = force[2];
    tx[i] = torque[0];
    ty[i] = torque[1];
    tz[i] = torque[2];
    if constexpr (kRecord) {
      record->energy[i] = energy;
      record->contacts[i] = touching;
      for (int m = 0; m < 6; ++m) record->moment[m][i] = moment[m];
    }
  }
  return {changes};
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
