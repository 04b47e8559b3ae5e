#include "granwave/integrate/reference_force_pass.hpp"

#include <algorithm>
#include <array>
#include <type_traits>
#include <variant>

#include "granwave/contact/pair_kernel.hpp"

namespace granwave {

namespace {

// What one particle's entries add up to.
struct EntrySums {
  double force[3] = {0, 0, 0}, torque[3] = {0, 0, 0}, moment[6] = {0, 0, 0, 0, 0, 0};
  double energy = 0.0;
  std::int32_t contacts = 0;
};

// Entry k of owned particle i: its pair from the lower-id side, with the entry's history,
// which it updates.
template <class Law>
PairOutput evaluate_entry(const Law& law, double dt, const ParticleStore& p, ContactList& list,
                          std::size_t i, std::size_t k) {
  const std::size_t j = list.partner[k];
  const bool lo = p.id[i] < list.partner_id[k];
  const std::size_t a = lo ? i : j, b = lo ? j : i;
  const double sign = lo ? 1.0 : -1.0;  // the shift seen from lo
  const Vec3& shift = list.shift(k);
  const PairInput in{
      {(p.r[0][a] - p.r[0][b]) + sign * shift.x, (p.r[1][a] - p.r[1][b]) + sign * shift.y,
       (p.r[2][a] - p.r[2][b]) + sign * shift.z},
      p.radius[a],
      p.radius[b],
      {p.v[0][a], p.v[1][a], p.v[2][a]},
      {p.v[0][b], p.v[1][b], p.v[2][b]},
      {p.w[0][a], p.w[1][a], p.w[2][a]},
      {p.w[0][b], p.w[1][b], p.w[2][b]}};
  std::array<double, Law::history_size + 1> history{};
  std::copy_n(list.history_of(k), Law::history_size, history.begin());
  const PairOutput c = evaluate_pair(law, in, History{history.data()}, dt);
  std::copy_n(history.begin(), Law::history_size, list.history_of(k));
  return c;
}

// Adds what the pair of an entry gives its particle: lo's force and moments, negated on
// the hi side, and the side's own torque and lever arm.
template <class Law, bool kRecord>
void add_entry(const Law& law, const PairOutput& c, bool lo, EntrySums& s) {
  const double* n = c.normal;
  const double* f = c.force;
  for (int d = 0; d < 3; ++d) s.force[d] = lo ? s.force[d] + f[d] : s.force[d] - f[d];
  const double lever = lo ? c.lever_self : c.lever_other;
  if constexpr (Law::TangentialType::is_active) {
    const double* ft = c.tangential;
    const double cross[3] = {n[1] * ft[2] - n[2] * ft[1], n[2] * ft[0] - n[0] * ft[2],
                             n[0] * ft[1] - n[1] * ft[0]};
    for (int d = 0; d < 3; ++d) s.torque[d] += -lever * cross[d];
  }
  if constexpr (kRecord) {
    s.contacts += c.touching ? 1 : 0;
    s.energy += 0.5 * c.energy;
    // The stress takes the arm to the contact point, a - delta/2, whatever the torque's.
    const double arm = -(lever - (0.5 - law.lever_share) * c.overlap);
    const double a0 = arm * n[0], a1 = arm * n[1], a2 = arm * n[2];
    const double m[6] = {a0 * f[0], a1 * f[1], a2 * f[2], a0 * f[2], a1 * f[2], a0 * f[1]};
    for (int q = 0; q < 6; ++q) s.moment[q] += m[q];
  }
}

template <class Law, bool kRecord>
std::int64_t reference_pass(const Law& law, double dt, ParticleStore& p, ContactList& list,
                            ContactRecord* record) {
  std::int64_t changes = 0;
  for (std::size_t i = 0; i < list.n_owners(); ++i) {
    EntrySums s;
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const PairOutput c = evaluate_entry(law, dt, p, list, i, k);
      const std::uint8_t state = c.touching ? 1 : 0;
      changes += state != list.touching[k];
      list.touching[k] = state;
      add_entry<Law, kRecord>(law, c, p.id[i] < list.partner_id[k], s);
    }
    for (int d = 0; d < 3; ++d) p.f[d][i] = s.force[d], p.t[d][i] = s.torque[d];
    if constexpr (kRecord) {
      record->energy[i] = s.energy;
      record->contacts[i] = s.contacts;
      for (int q = 0; q < 6; ++q) record->moment[q][i] = s.moment[q];
    }
  }
  return changes;
}

}  // namespace

ForcePassStats reference_forces(const AnyContactLaw& law, const BackgroundDamping& damping,
                                double dt, ParticleStore& particles, ContactList& contacts,
                                ContactRecord* record) {
  if (record) record->resize(particles.n_local());
  const std::int64_t changes = std::visit(
      [&](const auto& l) {
        using Law = std::decay_t<decltype(l)>;
        return record ? reference_pass<Law, true>(l, dt, particles, contacts, record)
                      : reference_pass<Law, false>(l, dt, particles, contacts, nullptr);
      },
      law);
  apply_background_damping(damping, particles);
  return {changes};
}

}  // namespace granwave
