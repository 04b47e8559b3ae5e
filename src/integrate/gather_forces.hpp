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
  const std::uint64_t* __restrict now = r.touching.data();
  std::uint8_t* __restrict state = list.touching.data();
  const double* __restrict fx = r.fx.data(), * __restrict fy = r.fy.data(), * __restrict fz = r.fz.data();
  const double *__restrict tx = r.torque[0].data(), *__restrict ty = r.torque[1].data(),
                          *__restrict tz = r.torque[2].data();
  const double* __restrict half_energy = r.half_energy.data();
  const double *__restrict m0 = r.moment[0].data(), *__restrict m1 = r.moment[1].data(),
                          *__restrict m2 = r.moment[2].data(), *__restrict m3 = r.moment[3].data(),
                          *__restrict m4 = r.moment[4].data(), *__restrict m5 = r.moment[5].data();
  std::int64_t changes = 0;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    double force[3] = {0.0, 0.0, 0.0}, torque[3] = {0.0, 0.0, 0.0};
    double energy = 0.0, moment[6] = {0, 0, 0, 0, 0, 0};
    std::int32_t touching = 0;
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const std::size_t w = item[k], q = side[k];
      changes += state[k] != now[w];  // each owned entry whose contact opened or closed
      state[k] = static_cast<std::uint8_t>(now[w]);
      force[0] += fx[q];
      force[1] += fy[q];
      force[2] += fz[q];
      if constexpr (Law::TangentialType::is_active) {
        torque[0] += tx[q];
        torque[1] += ty[q];
        torque[2] += tz[q];
      }
      if constexpr (kRecord) {
        touching += static_cast<std::int32_t>(now[w]);
        energy += half_energy[w];
        moment[0] += m0[q];
        moment[1] += m1[q];
        moment[2] += m2[q];
        moment[3] += m3[q];
        moment[4] += m4[q];
        moment[5] += m5[q];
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
