// Per-target header (force_pass_kernels.cpp): compiled once for every SIMD target, hence
// the toggle instead of `#pragma once`.
#if defined(GRANWAVE_INTEGRATE_EVALUATE_ITEMS_HPP) == defined(HWY_TARGET_TOGGLE)
#ifdef GRANWAVE_INTEGRATE_EVALUATE_ITEMS_HPP
#undef GRANWAVE_INTEGRATE_EVALUATE_ITEMS_HPP
#else
#define GRANWAVE_INTEGRATE_EVALUATE_ITEMS_HPP
#endif
// Pass 1 of the force pass (force_pass_kernels.cpp): every work item of the plan once, in
// canonical orientation. The kernel has no branches and the history is item-ordered, so
// the loop vectorises (`omp simd`); lanes compute exactly what scalar code would (no
// reassociation, no contraction). The columns are read and written through the views of
// force_columns.hpp.
#include <algorithm>

#include "force_columns.hpp"
#include "granwave/contact/pair_kernel.hpp"
#include "granwave/core/particles.hpp"
#include "granwave/integrate/force_pass.hpp"
#include "vector_loops.hpp"

HWY_BEFORE_NAMESPACE();
namespace granwave::HWY_NAMESPACE::detail {

// The geometry of one block of items between the two loops of a tangential law's pass.
struct GeometryColumns {
  static constexpr std::size_t kBlock = 256;  // 13 columns of 2 kB: well inside L1
  alignas(64) double touching[kBlock];
  alignas(64) double n0[kBlock], n1[kBlock], n2[kBlock];
  alignas(64) double vt0[kBlock], vt1[kBlock], vt2[kBlock];
  alignas(64) double lever_self[kBlock], lever_other[kBlock], overlap[kBlock];
  alignas(64) double force[kBlock], coulomb[kBlock], energy[kBlock];
  [[gnu::always_inline]] void store(std::size_t j, const PairGeometry& g) {
    touching[j] = g.touching ? 1.0 : 0.0;
    n0[j] = g.normal[0], n1[j] = g.normal[1], n2[j] = g.normal[2];
    vt0[j] = g.vt[0], vt1[j] = g.vt[1], vt2[j] = g.vt[2];
    lever_self[j] = g.lever_self, lever_other[j] = g.lever_other, overlap[j] = g.overlap;
    force[j] = g.normal_force.force, coulomb[j] = g.normal_force.coulomb;
    energy[j] = g.normal_force.energy;
  }
  [[gnu::always_inline]] PairGeometry load(std::size_t j) const {
    return {touching[j] != 0.0,
            {n0[j], n1[j], n2[j]},
            {vt0[j], vt1[j], vt2[j]},
            lever_self[j],
            lever_other[j],
            overlap[j],
            {force[j], coulomb[j], energy[j], 0.0}};
  }
};

// Returns the number of owned list entries whose contact opened or closed.
template <class Law, bool kRecord>
std::int64_t evaluate_items(const Law& law, double dt, const ParticleStore& p, const PairPlan& plan,
                            PairResults& r) {
  const ParticleMotion m(p);
  const PlanItems pl(plan);
  const PairColumns<false> out(r);
  const std::size_t items = plan.items();
  // A copy the loop can keep in registers: through the reference, the parameters (and
  // what is computed from them alone, such as 1/k_t) were reloaded for every vector.
  const Law local_law = law;
  // What the contact point's arm a - delta/2 lies below the torque's a - share * delta.
  const double stress_arm_cut = 0.5 - local_law.lever_share;
  const auto input = [&](std::size_t w, std::size_t a, std::size_t b)
      __attribute__((always_inline)) {
    return PairInput{{(m.rx[a] - m.rx[b]) + pl.sx[w], (m.ry[a] - m.ry[b]) + pl.sy[w],
                      (m.rz[a] - m.rz[b]) + pl.sz[w]},
                     pl.radius_lo[w],
                     pl.radius_hi[w],
                     {m.vx[a], m.vy[a], m.vz[a]},
                     {m.vx[b], m.vy[b], m.vz[b]},
                     {m.wx[a], m.wy[a], m.wz[a]},
                     {m.wx[b], m.wy[b], m.wz[b]}};
  };
  // Stores item w's results; returns the change of its owned entries' contact state.
  const auto store = [&](std::size_t w, PairOutput c) __attribute__((always_inline)) {
    const std::uint64_t state = c.touching ? 1 : 0;
    const std::int64_t changed = state != out.touching[w] ? pl.owned_entries[w] : 0;
    out.touching[w] = state;
    out.fx[w] = c.force[0];  // hi's is the exact negative: the gather subtracts it
    out.fy[w] = c.force[1];
    out.fz[w] = c.force[2];
    if constexpr (Law::TangentialType::is_active) {
      // contact_torque() for both partners, written out so that c stays in registers.
      const double n0 = c.normal[0], n1 = c.normal[1], n2 = c.normal[2];
      const double t0 = c.tangential[0], t1 = c.tangential[1], t2 = c.tangential[2];
      const double cross[3] = {n1 * t2 - n2 * t1, n2 * t0 - n0 * t2, n0 * t1 - n1 * t0};
      out.tx[w] = -c.lever_self * cross[0];
      out.ty[w] = -c.lever_self * cross[1];
      out.tz[w] = -c.lever_self * cross[2];
      out.tx[items + w] = -c.lever_other * cross[0];
      out.ty[items + w] = -c.lever_other * cross[1];
      out.tz[items + w] = -c.lever_other * cross[2];
    }
    if constexpr (kRecord) {
      // What each side's moment -a' n_a f_b needs (the gather forms it, with lo's n and
      // f for both sides: hi's are both negated).
      out.half_energy[w] = 0.5 * c.energy;
      out.nx[w] = c.normal[0];
      out.ny[w] = c.normal[1];
      out.nz[w] = c.normal[2];
      // The stress takes the arm to the contact point, a - delta/2, whatever the torque's
      // lever arm: from that arm, so that no radius column is read again (a contact-point
      // law subtracts an exact zero; an open pair's zeros stay zeros).
      out.lever_lo[w] = -(c.lever_self - stress_arm_cut * c.overlap);
      out.lever_hi[w] = -(c.lever_other - stress_arm_cut * c.overlap);
    }
    return changed;
  };
  std::int64_t changes = 0;
  const std::size_t width = plan.plane_width, stride = plan.plane_stride;
  const std::size_t general = plan.planes * stride;
  if constexpr (!Law::TangentialType::is_active) {
    // Lo planes (pair_plan.hpp): lo is the index along the plane, read without gathers.
    const auto item = [&](std::size_t w, std::size_t a, std::size_t b)
        __attribute__((always_inline)) {
      return store(w,
                   evaluate_pair(local_law, input(w, a, b), History{out.history + w, items}, dt));
    };
    for (std::size_t s = 0; s < plan.planes; ++s) {
      const std::size_t first = s * stride;
#pragma omp simd simdlen(kLanes <Law>) reduction(+ : changes) if (kVectorise)
      for (std::size_t i = 0; i < width; ++i) changes += item(first + i, i, pl.hi[first + i]);
    }
#pragma omp simd simdlen(kLanes <Law>) reduction(+ : changes) if (kVectorise)
    for (std::size_t w = general; w < items; ++w) changes += item(w, pl.lo[w], pl.hi[w]);
  } else {
    // Two loops per block of items, the stages of evaluate_pair, with the geometry kept
    // in L1-resident columns in between: each loop body is short enough for the core to
    // overlap consecutive vectors, whose square roots and divisions otherwise serialise.
    GeometryColumns g;  // on the stack: 26 kB, and nothing allocated
    const auto block = [&](std::size_t first, std::size_t count, auto lo_of)
        __attribute__((always_inline)) {
#pragma omp simd simdlen(kGeometryLanes) if (kVectorise)
      for (std::size_t j = 0; j < count; ++j) {
        const std::size_t w = first + j;
        const PairInput in = input(w, lo_of(w, j), pl.hi[w]);  // named: else built in memory
        g.store(j, pair_geometry(local_law, in, History{out.history + w, items}));
      }
#pragma omp simd simdlen(kLanes <Law>) reduction(+ : changes) if (kVectorise)
      for (std::size_t j = 0; j < count; ++j) {
        const std::size_t w = first + j;
        changes += store(w, finish_pair(local_law, g.load(j), History{out.history + w, items}, dt));
      }
    };
    for (std::size_t s = 0; s < plan.planes; ++s)
      for (std::size_t begin = 0; begin < width; begin += GeometryColumns::kBlock) {
        const std::size_t first = s * stride + begin;
        block(first, std::min(GeometryColumns::kBlock, width - begin),
              [begin](std::size_t, std::size_t j) { return begin + j; });
      }
    for (std::size_t first = general; first < items; first += GeometryColumns::kBlock)
      block(first, std::min(GeometryColumns::kBlock, items - first),
            [lo = pl.lo](std::size_t w, std::size_t) { return lo[w]; });
  }
  return changes;
}

}  // namespace granwave::HWY_NAMESPACE::detail
HWY_AFTER_NAMESPACE();

#endif  // per-target toggle
