#pragma once
// Pass 2 of the force pass (force_pass.cpp): every owned particle sums its entries'
// values in partner-id order, reading each from its side of the item (PairPlan), so the
// order is the partner-id order on any decomposition and each sum is what the particle
// would compute itself. Items that do not touch carry zero force, so no test is needed.
// Scalar on purpose: with the entries of a particle adjacent, plain loads beat the
// hardware gathers a loop over particles would need (measured in docs/performance.md).
#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/integrate/force_pass.hpp"

namespace granwave::detail {

template <class Law, bool kRecord>
std::int64_t gather_forces(ParticleStore& p, ContactList& list, const PairPlan& plan,
                           const PairResults& r, ContactRecord* record) {
  const std::uint32_t* __restrict item = plan.item_of_entry.data(), * __restrict side =
                                                                        plan.side_of_entry.data();
  const std::uint8_t* __restrict now = r.touching.data();
  std::uint8_t* __restrict state = list.touching.data();
  const double* __restrict fx = r.fx.data(), * __restrict fy = r.fy.data(), * __restrict fz = r.fz.data();
  const double *__restrict tx = r.torque[0].data(), *__restrict ty = r.torque[1].data(),
                          *__restrict tz = r.torque[2].data();
  const double *__restrict e = r.energy.data(), *__restrict nx = r.nx.data(),
                          *__restrict ny = r.ny.data(), *__restrict nz = r.nz.data(),
                          *__restrict lever = r.lever.data();
  std::int64_t changes = 0;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    double force[3] = {0.0, 0.0, 0.0}, torque[3] = {0.0, 0.0, 0.0};
    double energy = 0.0, moment[6] = {0, 0, 0, 0, 0, 0};
    std::int32_t touching = 0;
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const std::size_t w = item[k], q = side[k];
      changes += state[k] != now[w];  // each owned entry whose contact opened or closed
      state[k] = now[w];
      force[0] += fx[q];
      force[1] += fy[q];
      force[2] += fz[q];
      if constexpr (Law::TangentialType::is_active) {
        torque[0] += tx[q];
        torque[1] += ty[q];
        torque[2] += tz[q];
      }
      if constexpr (kRecord) {
        touching += now[w];
        energy += 0.5 * e[w];
        // Branch from the centre to the contact point: -a' n_own, with n_own = sign n
        // and f_own = sign f; the product is -a' n f for both partners.
        const double a = lever[q];
        const double n[3] = {nx[w], ny[w], nz[w]};
        const double fc[3] = {fx[w], fy[w], fz[w]};
        moment[0] += -a * n[0] * fc[0];
        moment[1] += -a * n[1] * fc[1];
        moment[2] += -a * n[2] * fc[2];
        moment[3] += -a * n[0] * fc[2];
        moment[4] += -a * n[1] * fc[2];
        moment[5] += -a * n[0] * fc[1];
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

}  // namespace granwave::detail
