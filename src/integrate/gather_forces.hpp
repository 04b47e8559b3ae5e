#pragma once
// Pass 2 of the force pass (force_pass.cpp): every owned particle sums its entries'
// values in partner-id order, so the order is the partner-id order on any decomposition
// and each sum is what the particle would compute itself. Items that do not touch carry
// zero values, so no test is needed.
//
// Partners are sorted by id, so a particle's entries are first those where it is hi,
// then those where it is lo, and its first lo entries are its items in the lo planes
// (pair_plan.hpp). The sums therefore run in three phases, each continuing the sums of
// the one before, in the same order as one loop over the entries:
//   hi entries   per particle, scalar: subtract lo's force (bitwise adding its negative,
//                what hi would compute itself) and add the hi-side columns;
//   lo planes    vectorised over particles, plane after plane: plain loads, and padding
//                items add zeros, which leave every sum unchanged (a sum that starts at
//                +0.0 and only adds or subtracts is never -0.0);
//   other lo     the few particles with more lo entries than planes, scalar.
#include <algorithm>
#include <type_traits>

#include "granwave/core/contact_list.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/integrate/force_pass.hpp"

namespace granwave::detail {

template <class Law, bool kRecord>
void gather_forces(ParticleStore& p, const ContactList& list, const PairPlan& plan,
                   const PairResults& r, ContactRecord* record) {
  constexpr bool kTorque = Law::TangentialType::is_active;
  const std::uint32_t* __restrict item = plan.item_of_entry.data(), * __restrict first_lo =
                                                                        plan.first_lo_entry.data();
  const std::uint64_t* __restrict now = r.touching.data();
  const double* __restrict fx = r.fx.data(), * __restrict fy = r.fy.data(), * __restrict fz = r.fz.data();
  const double *__restrict tx = r.torque[0].data(), *__restrict ty = r.torque[1].data(),
                          *__restrict tz = r.torque[2].data();
  const double* __restrict half_energy = r.half_energy.data();
  const double *__restrict nx = r.normal[0].data(), *__restrict ny = r.normal[1].data(),
                          *__restrict nz = r.normal[2].data();
  const double* __restrict lever_lo = r.lever_lo.data(), * __restrict lever_hi = r.lever_hi.data();
  double* __restrict f0 = p.f[0].data(), * __restrict f1 = p.f[1].data(), * __restrict f2 = p.f[2].data();
  double* __restrict t0 = p.t[0].data(), * __restrict t1 = p.t[1].data(), * __restrict t2 = p.t[2].data();
  double* __restrict energy = kRecord ? record->energy.data() : nullptr;
  std::int32_t* __restrict contacts = kRecord ? record->contacts.data() : nullptr;
  double* __restrict e0 = nullptr, * __restrict e1 = nullptr, * __restrict e2 = nullptr, * __restrict e3 = nullptr, * __restrict e4 = nullptr, * __restrict e5 = nullptr;
  if constexpr (kRecord) {
    e0 = record->moment[0].data(), e1 = record->moment[1].data(), e2 = record->moment[2].data();
    e3 = record->moment[3].data(), e4 = record->moment[4].data(), e5 = record->moment[5].data();
  }

  // One particle's sums, in registers while its entries are added.
  struct Sums {
    double f[3], t[3], energy, m[6];
    std::int32_t contacts;
  };
  const auto load = [&](std::size_t i) __attribute__((always_inline)) {
    Sums s{{f0[i], f1[i], f2[i]}, {t0[i], t1[i], t2[i]}, 0.0, {0, 0, 0, 0, 0, 0}, 0};
    if constexpr (kRecord)
      s.energy = energy[i], s.contacts = contacts[i], s.m[0] = e0[i], s.m[1] = e1[i],
      s.m[2] = e2[i], s.m[3] = e3[i], s.m[4] = e4[i], s.m[5] = e5[i];
    return s;
  };
  const auto store = [&](std::size_t i, const Sums& s) __attribute__((always_inline)) {
    f0[i] = s.f[0], f1[i] = s.f[1], f2[i] = s.f[2];
    t0[i] = s.t[0], t1[i] = s.t[1], t2[i] = s.t[2];
    if constexpr (kRecord)
      energy[i] = s.energy, contacts[i] = s.contacts, e0[i] = s.m[0], e1[i] = s.m[1],
      e2[i] = s.m[2], e3[i] = s.m[3], e4[i] = s.m[4], e5[i] = s.m[5];
  };
  // Adds item w's values, its per-side ones read at q; on the hi side the force is
  // subtracted and the lever arm is hi's.
  const auto add = [&](Sums & s, std::size_t w, std::size_t q, auto hi)
      __attribute__((always_inline)) {
    if constexpr (decltype(hi)::value) {
      s.f[0] -= fx[w], s.f[1] -= fy[w], s.f[2] -= fz[w];
    } else {
      s.f[0] += fx[w], s.f[1] += fy[w], s.f[2] += fz[w];
    }
    if constexpr (kTorque) s.t[0] += tx[q], s.t[1] += ty[q], s.t[2] += tz[q];
    if constexpr (kRecord) {
      s.contacts += static_cast<std::int32_t>(now[w]);
      s.energy += half_energy[w];
      // Each side's moment -a' n_a f_b, with lo's n and f (hi's are both negated).
      const double lever = decltype(hi)::value ? lever_hi[w] : lever_lo[w];
      const double a0 = lever * nx[w], a1 = lever * ny[w], a2 = lever * nz[w];
      s.m[0] += a0 * fx[w], s.m[1] += a1 * fy[w], s.m[2] += a2 * fz[w];
      s.m[3] += a0 * fz[w], s.m[4] += a1 * fz[w], s.m[5] += a0 * fy[w];
    }
  };
  const std::size_t n = p.n_local(), width = plan.plane_width, stride = plan.plane_stride;
  const std::size_t items = plan.items();
  for (std::size_t i = 0; i < n; ++i) {
    Sums s{{0, 0, 0}, {0, 0, 0}, 0.0, {0, 0, 0, 0, 0, 0}, 0};
    for (std::size_t k = list.begin(i); k < first_lo[i]; ++k)
      add(s, item[k], items + item[k], std::true_type{});
    store(i, s);
  }
  // In blocks of particles whose sums stay in the L1 cache from one plane to the next.
  constexpr std::size_t kBlock = 128;
  for (std::size_t begin = 0; begin < width; begin += kBlock) {
    const std::size_t end = std::min(begin + kBlock, width);
    for (std::size_t first = 0; first < plan.planes * stride; first += stride) {
#pragma omp simd
      for (std::size_t i = begin; i < end; ++i) {
        const std::size_t w = first + i;  // lo's side of a plane item is the item itself
        f0[i] += fx[w], f1[i] += fy[w], f2[i] += fz[w];
        if constexpr (kTorque) t0[i] += tx[w], t1[i] += ty[w], t2[i] += tz[w];
      }
      // A loop of its own: with all columns in one loop, their rows (at the same index)
      // compete for the same cache sets.
      if constexpr (kRecord) {
#pragma omp simd
        for (std::size_t i = begin; i < end; ++i) {
          const std::size_t w = first + i;
          contacts[i] += static_cast<std::int32_t>(now[w]);
          energy[i] += half_energy[w];
          const double a0 = lever_lo[w] * nx[w], a1 = lever_lo[w] * ny[w], a2 = lever_lo[w] * nz[w];
          e0[i] += a0 * fx[w], e1[i] += a1 * fy[w], e2[i] += a2 * fz[w];
          e3[i] += a0 * fz[w], e4[i] += a1 * fz[w], e5[i] += a0 * fy[w];
        }
      }
    }
  }
  for (const std::size_t i : plan.beyond_planes) {
    Sums s = load(i);
    for (std::size_t k = first_lo[i] + plan.planes; k < list.end(i); ++k)
      add(s, item[k], item[k], std::false_type{});
    store(i, s);
  }
}

}  // namespace granwave::detail
