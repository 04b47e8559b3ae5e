// Per-target header (force_pass_kernels.cpp): compiled once for every SIMD target, hence
// the toggle instead of `#pragma once`.
#if defined(GRANWAVE_INTEGRATE_GATHER_FORCES_HPP) == defined(HWY_TARGET_TOGGLE)
#ifdef GRANWAVE_INTEGRATE_GATHER_FORCES_HPP
#undef GRANWAVE_INTEGRATE_GATHER_FORCES_HPP
#else
#define GRANWAVE_INTEGRATE_GATHER_FORCES_HPP
#endif
// Pass 2 of the force pass (force_pass_kernels.cpp): every owned particle sums its entries'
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

#include "force_columns.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/integrate/force_pass.hpp"
#include "vector_loops.hpp"

HWY_BEFORE_NAMESPACE();
namespace granwave::HWY_NAMESPACE::detail {

template <class Law, bool kRecord>
void gather_forces(ParticleStore& p, const PairPlan& plan, const PairResults& r,
                   ContactRecord* record) {
  constexpr bool kTorque = Law::TangentialType::is_active;
  const PlanEntries pe(plan);
  const PairColumns<true> in(r);
  const ParticleLoads out(p);
  const RecordColumns rec(kRecord ? record : nullptr);

  // One particle's sums, in registers while its entries are added.
  struct Sums {
    double f[3], t[3], energy, m[6];
    std::int32_t contacts;
  };
  const auto load = [&](std::size_t i) __attribute__((always_inline)) {
    Sums s{{out.f0[i], out.f1[i], out.f2[i]},
           {out.t0[i], out.t1[i], out.t2[i]},
           0.0,
           {0, 0, 0, 0, 0, 0},
           0};
    if constexpr (kRecord)
      s.energy = rec.energy[i], s.contacts = rec.contacts[i], s.m[0] = rec.e0[i],
      s.m[1] = rec.e1[i], s.m[2] = rec.e2[i], s.m[3] = rec.e3[i], s.m[4] = rec.e4[i],
      s.m[5] = rec.e5[i];
    return s;
  };
  const auto store = [&](std::size_t i, const Sums& s) __attribute__((always_inline)) {
    out.f0[i] = s.f[0], out.f1[i] = s.f[1], out.f2[i] = s.f[2];
    out.t0[i] = s.t[0], out.t1[i] = s.t[1], out.t2[i] = s.t[2];
    if constexpr (kRecord)
      rec.energy[i] = s.energy, rec.contacts[i] = s.contacts, rec.e0[i] = s.m[0],
      rec.e1[i] = s.m[1], rec.e2[i] = s.m[2], rec.e3[i] = s.m[3], rec.e4[i] = s.m[4],
      rec.e5[i] = s.m[5];
  };
  // Adds item w's values, its per-side ones read at q; on the hi side the force is
  // subtracted and the lever arm is hi's.
  const auto add = [&](Sums & s, std::size_t w, std::size_t q, auto hi)
      __attribute__((always_inline)) {
    if constexpr (decltype(hi)::value) {
      s.f[0] -= in.fx[w], s.f[1] -= in.fy[w], s.f[2] -= in.fz[w];
    } else {
      s.f[0] += in.fx[w], s.f[1] += in.fy[w], s.f[2] += in.fz[w];
    }
    if constexpr (kTorque) s.t[0] += in.tx[q], s.t[1] += in.ty[q], s.t[2] += in.tz[q];
    if constexpr (kRecord) {
      s.contacts += static_cast<std::int32_t>(in.touching[w]);
      s.energy += in.half_energy[w];
      // Each side's moment -a' n_a f_b, with lo's n and f (hi's are both negated).
      const double lever = decltype(hi)::value ? in.lever_hi[w] : in.lever_lo[w];
      const double a0 = lever * in.nx[w], a1 = lever * in.ny[w], a2 = lever * in.nz[w];
      s.m[0] += a0 * in.fx[w], s.m[1] += a1 * in.fy[w], s.m[2] += a2 * in.fz[w];
      s.m[3] += a0 * in.fz[w], s.m[4] += a1 * in.fz[w], s.m[5] += a0 * in.fy[w];
    }
  };
  const std::size_t n = p.n_local(), width = plan.plane_width, stride = plan.plane_stride;
  const std::size_t items = plan.items();
  for (std::size_t i = 0; i < n; ++i) {
    Sums s{{0, 0, 0}, {0, 0, 0}, 0.0, {0, 0, 0, 0, 0, 0}, 0};
    for (std::size_t k = pe.offset[i]; k < pe.first_lo[i]; ++k)
      add(s, pe.item[k], items + pe.item[k], std::true_type{});
    store(i, s);
  }
  // In blocks of particles whose sums stay in the L1 cache from one plane to the next.
  constexpr std::size_t kBlock = 128;
  for (std::size_t begin = 0; begin < width; begin += kBlock) {
    const std::size_t end = std::min(begin + kBlock, width);
    for (std::size_t first = 0; first < plan.planes * stride; first += stride) {
#pragma omp simd if (kVectorise)
      for (std::size_t i = begin; i < end; ++i) {
        const std::size_t w = first + i;  // lo's side of a plane item is the item itself
        out.f0[i] += in.fx[w], out.f1[i] += in.fy[w], out.f2[i] += in.fz[w];
        if constexpr (kTorque) out.t0[i] += in.tx[w], out.t1[i] += in.ty[w], out.t2[i] += in.tz[w];
      }
      // A loop of its own: with all columns in one loop, their rows (at the same index)
      // compete for the same cache sets.
      if constexpr (kRecord) {
#pragma omp simd if (kVectorise)
        for (std::size_t i = begin; i < end; ++i) {
          const std::size_t w = first + i;
          rec.contacts[i] += static_cast<std::int32_t>(in.touching[w]);
          rec.energy[i] += in.half_energy[w];
          const double lever = in.lever_lo[w];
          const double a0 = lever * in.nx[w], a1 = lever * in.ny[w], a2 = lever * in.nz[w];
          rec.e0[i] += a0 * in.fx[w], rec.e1[i] += a1 * in.fy[w], rec.e2[i] += a2 * in.fz[w];
          rec.e3[i] += a0 * in.fz[w], rec.e4[i] += a1 * in.fz[w], rec.e5[i] += a0 * in.fy[w];
        }
      }
    }
  }
  for (const std::size_t i : plan.beyond_planes) {
    Sums s = load(i);
    for (std::size_t k = pe.first_lo[i] + plan.planes; k < pe.offset[i + 1]; ++k)
      add(s, pe.item[k], pe.item[k], std::false_type{});
    store(i, s);
  }
}

}  // namespace granwave::HWY_NAMESPACE::detail
HWY_AFTER_NAMESPACE();

#endif  // per-target toggle
