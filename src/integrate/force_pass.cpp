#include "granwave/integrate/force_pass.hpp"

#include "granwave/contact/pair_kernel.hpp"

namespace granwave {

// Every element is overwritten by the pass, so no clearing is needed.
void ContactRecord::resize(std::size_t n) {
  energy.resize(n);
  for (auto& m : moment) m.resize(n);
  contacts.resize(n);
}

void start_results(const PairPlan& plan, const ContactList& contacts, PairResults& results) {
  results.touching.resize(plan.items());
  for (std::size_t w = 0; w < plan.items(); ++w)
    results.touching[w] = contacts.touching[plan.entry[w]];
}

namespace {

template <class Law, bool kRecord>
void resize_results(PairResults& r, std::size_t items) {
  for (auto* v : {&r.fx, &r.fy, &r.fz}) v->resize(items);
  if constexpr (Law::TangentialType::is_active)
    for (int d = 0; d < 3; ++d) {
      r.tlo[d].resize(items);
      r.thi[d].resize(items);
    }
  if constexpr (kRecord)
    for (auto* v : {&r.energy, &r.nx, &r.ny, &r.nz, &r.lever_lo, &r.lever_hi}) v->resize(items);
}

// Pass 1: every work item once, in canonical orientation. Plain pointers marked restrict:
// the byte-sized contact flags written here could otherwise alias every column.
template <class Law, bool kRecord>
std::int64_t evaluate_items(const Law& law, double dt, const ParticleStore& p, ContactList& list,
                            const PairPlan& plan, PairResults& r) {
  constexpr int kHistory = Law::history_size;
  const double *__restrict rx = p.r[0].data(), *__restrict ry = p.r[1].data(),
                          *__restrict rz = p.r[2].data();
  const double *__restrict vx = p.v[0].data(), *__restrict vy = p.v[1].data(),
                          *__restrict vz = p.v[2].data();
  const double *__restrict wx = p.w[0].data(), *__restrict wy = p.w[1].data(),
                          *__restrict wz = p.w[2].data();
  const double* __restrict radius = p.radius.data();
  const std::uint32_t *__restrict lo = plan.lo.data(), *__restrict hi = plan.hi.data(),
                                 *__restrict entry = plan.entry.data();
  const double *__restrict sx = plan.sx.data(), *__restrict sy = plan.sy.data(),
                          *__restrict sz = plan.sz.data();
  double* __restrict history = list.history.data();
  std::uint8_t* __restrict touching = r.touching.data();
  double* __restrict fx = r.fx.data(), * __restrict fy = r.fy.data(), * __restrict fz = r.fz.data();
  const std::uint8_t* __restrict weight = plan.owned_entries.data();
  const std::size_t items = plan.items();
  std::int64_t changes = 0;
  for (std::size_t w = 0; w < items; ++w) {
    const std::size_t a = lo[w], b = hi[w];
    const PairInput in{{(rx[a] - rx[b]) + sx[w], (ry[a] - ry[b]) + sy[w], (rz[a] - rz[b]) + sz[w]},
                       radius[a],
                       radius[b],
                       {vx[a], vy[a], vz[a]},
                       {vx[b], vy[b], vz[b]},
                       {wx[a], wy[a], wz[a]},
                       {wx[b], wy[b], wz[b]}};
    const PairOutput c = evaluate_pair(law, in, history + std::size_t{entry[w]} * kHistory, dt);
    const std::uint8_t now = c.touching ? 1 : 0;
    changes += weight[w] * (now != touching[w]);  // counted once per owned entry
    touching[w] = now;
    fx[w] = c.force[0];
    fy[w] = c.force[1];
    fz[w] = c.force[2];
    if constexpr (Law::TangentialType::is_active) {
      double t_lo[3], t_hi[3];
      contact_torque(c, c.lever_self, t_lo);
      contact_torque(c, c.lever_other, t_hi);
      for (int d = 0; d < 3; ++d) {
        r.tlo[d][w] = t_lo[d];
        r.thi[d][w] = t_hi[d];
      }
    }
    if constexpr (kRecord) {
      r.energy[w] = c.energy;
      r.nx[w] = c.normal[0];
      r.ny[w] = c.normal[1];
      r.nz[w] = c.normal[2];
      r.lever_lo[w] = c.lever_self;
      r.lever_hi[w] = c.lever_other;
    }
  }
  return changes;
}

// Pass 2: each owned particle sums its entries' items in partner-id order; the sign flip
// for the hi side is exact, so the result is what the particle would compute itself.
// Items that do not touch carry zero force, so no test is needed.
template <class Law, bool kRecord>
void gather(ParticleStore& p, ContactList& list, const PairPlan& plan, const PairResults& r,
            ContactRecord* record) {
  const std::uint32_t* __restrict item = plan.item_of_entry.data();
  const double* __restrict sign = plan.sign.data();
  const std::uint8_t* __restrict now = r.touching.data();
  std::uint8_t* __restrict state = list.touching.data();
  const double* __restrict fx = r.fx.data(), * __restrict fy = r.fy.data(), * __restrict fz = r.fz.data();
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    double force[3] = {0.0, 0.0, 0.0}, torque[3] = {0.0, 0.0, 0.0};
    double energy = 0.0, moment[6] = {0, 0, 0, 0, 0, 0};
    std::int32_t touching = 0;
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const std::size_t w = item[k];
      const double s = sign[k];
      state[k] = now[w];
      force[0] += s * fx[w];
      force[1] += s * fy[w];
      force[2] += s * fz[w];
      if constexpr (Law::TangentialType::is_active)
        for (int d = 0; d < 3; ++d) torque[d] += s > 0.0 ? r.tlo[d][w] : r.thi[d][w];
      if constexpr (kRecord) {
        touching += now[w];
        energy += 0.5 * r.energy[w];
        // Branch from the centre to the contact point: -a' n_own, with n_own = sign n
        // and f_own = sign f; the product is -a' n f for both partners.
        const double lever = s > 0.0 ? r.lever_lo[w] : r.lever_hi[w];
        const double n[3] = {r.nx[w], r.ny[w], r.nz[w]};
        const double fc[3] = {fx[w], fy[w], fz[w]};
        moment[0] += -lever * n[0] * fc[0];
        moment[1] += -lever * n[1] * fc[1];
        moment[2] += -lever * n[2] * fc[2];
        moment[3] += -lever * n[0] * fc[2];
        moment[4] += -lever * n[1] * fc[2];
        moment[5] += -lever * n[0] * fc[1];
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
}

template <class Law, bool kRecord>
ForcePassStats force_pass(const Law& law, double dt, ParticleStore& p, ContactList& list,
                          const PairPlan& plan, PairResults& r, ContactRecord* record) {
  resize_results<Law, kRecord>(r, plan.items());
  const std::int64_t changes = evaluate_items<Law, kRecord>(law, dt, p, list, plan, r);
  gather<Law, kRecord>(p, list, plan, r, record);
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
                              ParticleStore& particles, ContactList& contacts, const PairPlan& plan,
                              PairResults& results, ContactRecord* record) {
  if (record) record->resize(particles.n_local());
  const ForcePassStats stats = std::visit(
      [&](const auto& l) {
        using Law = std::decay_t<decltype(l)>;
        return record ? force_pass<Law, true>(l, dt, particles, contacts, plan, results, record)
                      : force_pass<Law, false>(l, dt, particles, contacts, plan, results, nullptr);
      },
      law);
  apply_background_damping(damping, particles);
  return stats;
}

ForcePassStats compute_forces(const AnyContactLaw& law, const BackgroundDamping& damping, double dt,
                              ParticleStore& particles, ContactList& contacts,
                              ContactRecord* record) {
  const PairPlan plan = plan_pairs(particles, contacts);
  PairResults results;
  start_results(plan, contacts, results);
  return compute_forces(law, damping, dt, particles, contacts, plan, results, record);
}

}  // namespace granwave
