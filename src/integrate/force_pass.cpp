#include "granwave/integrate/force_pass.hpp"

#include <stdexcept>

#include "granwave/contact/pair_kernel.hpp"

namespace granwave {

// Every element is overwritten by the pass, so no clearing is needed.
void ContactRecord::resize(std::size_t n) {
  energy.resize(n);
  for (auto& m : moment) m.resize(n);
  contacts.resize(n);
}

void start_results(const PairPlan& plan, const ContactList& contacts, PairResults& results) {
  const std::size_t items = plan.items(), h = static_cast<std::size_t>(contacts.history_size());
  results.touching.resize(items);
  results.history.resize(items * h);
  for (std::size_t w = 0; w < items; ++w) {
    results.touching[w] = contacts.touching[plan.entry[w]];
    for (std::size_t k = 0; k < h; ++k)
      results.history[k * items + w] = contacts.history[plan.entry[w] * h + k];
  }
}

void store_history(const PairPlan& plan, const PairResults& results, ContactList& contacts) {
  const std::size_t items = plan.items(), h = static_cast<std::size_t>(contacts.history_size());
  if (results.history.size() != items * h)
    throw std::logic_error("store_history: results do not belong to this plan");
  for (std::size_t w = 0; w < items; ++w)
    for (std::size_t k = 0; k < h; ++k)
      contacts.history[plan.entry[w] * h + k] = results.history[k * items + w];
  sync_mirrors(plan, contacts);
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
// the byte-sized contact flags written here could otherwise alias every column. The
// kernel has no branches and the history is item-ordered, so the loop vectorises; lanes
// compute exactly what the scalar code would (no reassociation, no contraction).
template <class Law, bool kRecord>
void evaluate_items(const Law& law, double dt, const ParticleStore& p, const PairPlan& plan,
                    PairResults& r) {
  const double *__restrict rx = p.r[0].data(), *__restrict ry = p.r[1].data(),
                          *__restrict rz = p.r[2].data();
  const double *__restrict vx = p.v[0].data(), *__restrict vy = p.v[1].data(),
                          *__restrict vz = p.v[2].data();
  const double *__restrict wx = p.w[0].data(), *__restrict wy = p.w[1].data(),
                          *__restrict wz = p.w[2].data();
  const double* __restrict radius = p.radius.data();
  const std::uint32_t* __restrict lo = plan.lo.data(), * __restrict hi = plan.hi.data();
  const double *__restrict sx = plan.sx.data(), *__restrict sy = plan.sy.data(),
                          *__restrict sz = plan.sz.data();
  double* __restrict history = r.history.data();
  std::uint8_t* __restrict touching = r.touching.data();
  double* __restrict fx = r.fx.data(), * __restrict fy = r.fy.data(), * __restrict fz = r.fz.data();
  // One named pointer per column: an array of pointers would be reloaded in the loop.
  const bool spins = Law::TangentialType::is_active;
  double *__restrict tlo_x = spins ? r.tlo[0].data() : nullptr,
                    *__restrict tlo_y = spins ? r.tlo[1].data() : nullptr,
                    *__restrict tlo_z = spins ? r.tlo[2].data() : nullptr,
                    *__restrict thi_x = spins ? r.thi[0].data() : nullptr,
                    *__restrict thi_y = spins ? r.thi[1].data() : nullptr,
                    *__restrict thi_z = spins ? r.thi[2].data() : nullptr;
  double *__restrict energy = r.energy.data(), *__restrict nx = r.nx.data(),
                    *__restrict ny = r.ny.data(), *__restrict nz = r.nz.data(),
                    *__restrict lever_lo = r.lever_lo.data(),
                    *__restrict lever_hi = r.lever_hi.data();
  const std::size_t items = plan.items();
#pragma omp simd
  for (std::size_t w = 0; w < items; ++w) {
    const std::size_t a = lo[w], b = hi[w];
    const PairInput in{{(rx[a] - rx[b]) + sx[w], (ry[a] - ry[b]) + sy[w], (rz[a] - rz[b]) + sz[w]},
                       radius[a],
                       radius[b],
                       {vx[a], vy[a], vz[a]},
                       {vx[b], vy[b], vz[b]},
                       {wx[a], wy[a], wz[a]},
                       {wx[b], wy[b], wz[b]}};
    const PairOutput c = evaluate_pair(law, in, History{history + w, items}, dt);
    touching[w] = c.touching ? 1 : 0;
    fx[w] = c.force[0];
    fy[w] = c.force[1];
    fz[w] = c.force[2];
    if constexpr (Law::TangentialType::is_active) {
      // contact_torque() for both partners, written out so that c stays in registers.
      const double n0 = c.normal[0], n1 = c.normal[1], n2 = c.normal[2];
      const double t0 = c.tangential[0], t1 = c.tangential[1], t2 = c.tangential[2];
      const double cross[3] = {n1 * t2 - n2 * t1, n2 * t0 - n0 * t2, n0 * t1 - n1 * t0};
      tlo_x[w] = -c.lever_self * cross[0];
      tlo_y[w] = -c.lever_self * cross[1];
      tlo_z[w] = -c.lever_self * cross[2];
      thi_x[w] = -c.lever_other * cross[0];
      thi_y[w] = -c.lever_other * cross[1];
      thi_z[w] = -c.lever_other * cross[2];
    }
    if constexpr (kRecord) {
      energy[w] = c.energy;
      nx[w] = c.normal[0];
      ny[w] = c.normal[1];
      nz[w] = c.normal[2];
      lever_lo[w] = c.lever_self;
      lever_hi[w] = c.lever_other;
    }
  }
}

// Pass 2: each owned particle sums its entries' items in partner-id order; the sign flip
// for the hi side is exact, so the result is what the particle would compute itself.
// Items that do not touch carry zero force, so no test is needed.
template <class Law, bool kRecord>
std::int64_t gather(ParticleStore& p, ContactList& list, const PairPlan& plan, const PairResults& r,
                    ContactRecord* record) {
  const std::uint32_t* __restrict item = plan.item_of_entry.data();
  const double* __restrict sign = plan.sign.data();
  const std::uint8_t* __restrict now = r.touching.data();
  std::uint8_t* __restrict state = list.touching.data();
  const double* __restrict fx = r.fx.data(), * __restrict fy = r.fy.data(), * __restrict fz = r.fz.data();
  std::int64_t changes = 0;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    double force[3] = {0.0, 0.0, 0.0}, torque[3] = {0.0, 0.0, 0.0};
    double energy = 0.0, moment[6] = {0, 0, 0, 0, 0, 0};
    std::int32_t touching = 0;
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const std::size_t w = item[k];
      const double s = sign[k];
      changes += state[k] != now[w];  // each owned entry whose contact opened or closed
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
  return changes;
}

template <class Law, bool kRecord>
ForcePassStats force_pass(const Law& law, double dt, ParticleStore& p, ContactList& list,
                          const PairPlan& plan, PairResults& r, ContactRecord* record) {
  resize_results<Law, kRecord>(r, plan.items());
  evaluate_items<Law, kRecord>(law, dt, p, plan, r);
  return {gather<Law, kRecord>(p, list, plan, r, record)};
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
  const ForcePassStats stats =
      compute_forces(law, damping, dt, particles, contacts, plan, results, record);
  store_history(plan, results, contacts);
  return stats;
}

}  // namespace granwave
