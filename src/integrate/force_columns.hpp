#pragma once
// Views of the columns the force pass reads and writes: plain pointers, restrict-qualified
// here and nowhere else. Restrict matters because the pass writes contact flags, history
// and per-item results that the compiler could otherwise not tell apart from the columns
// it reads, and it would reload them (or give up on a vector loop) after every store.
// Views are built once per pass, outside the loops, and passed by value: copies whose
// fields the compiler keeps in registers. Named fields, not arrays of pointers, which
// were reloaded inside the loops.
#include <cstdint>
#include <type_traits>

#include "granwave/core/particles.hpp"
#include "granwave/integrate/force_pass.hpp"
#include "granwave/integrate/pair_plan.hpp"

namespace granwave::detail {

template <class T>
using ReadColumn = const T* __restrict;
template <class T>
using WriteColumn = T* __restrict;

// Positions, velocities and spins of the store (owned particles and ghosts).
struct ParticleMotion {
  ReadColumn<double> rx, ry, rz, vx, vy, vz, wx, wy, wz;
  explicit ParticleMotion(const ParticleStore& p)
      : rx(p.r[0].data()),
        ry(p.r[1].data()),
        rz(p.r[2].data()),
        vx(p.v[0].data()),
        vy(p.v[1].data()),
        vz(p.v[2].data()),
        wx(p.w[0].data()),
        wy(p.w[1].data()),
        wz(p.w[2].data()) {}
};

// Forces and torques of the store, which the gather sums into.
struct ParticleLoads {
  WriteColumn<double> f0, f1, f2, t0, t1, t2;
  explicit ParticleLoads(ParticleStore& p)
      : f0(p.f[0].data()),
        f1(p.f[1].data()),
        f2(p.f[2].data()),
        t0(p.t[0].data()),
        t1(p.t[1].data()),
        t2(p.t[2].data()) {}
};

// What the item loop reads of the plan: each item's pair, shift and radii.
struct PlanItems {
  ReadColumn<std::uint64_t> lo, hi, owned_entries;
  ReadColumn<double> sx, sy, sz, radius_lo, radius_hi;
  explicit PlanItems(const PairPlan& plan)
      : lo(plan.lo.data()),
        hi(plan.hi.data()),
        owned_entries(plan.owned_entries.data()),
        sx(plan.sx.data()),
        sy(plan.sy.data()),
        sz(plan.sz.data()),
        radius_lo(plan.radius_lo.data()),
        radius_hi(plan.radius_hi.data()) {}
};

// What the gather reads of the plan: each entry's item and each particle's entries.
struct PlanEntries {
  ReadColumn<std::uint32_t> item, first_lo, offset;
  explicit PlanEntries(const PairPlan& plan)
      : item(plan.item_of_entry.data()),
        first_lo(plan.first_lo_entry.data()),
        offset(plan.entry_offset.data()) {}
};

// The item columns of PairResults: written by the item loop (kRead false), read by the
// gather (kRead true).
template <bool kRead>
struct PairColumns {
  template <class T>
  using Column = std::conditional_t<kRead, ReadColumn<T>, WriteColumn<T>>;
  using Results = std::conditional_t<kRead, const PairResults, PairResults>;
  Column<std::uint64_t> touching;
  Column<double> history, fx, fy, fz, tx, ty, tz;
  Column<double> half_energy, nx, ny, nz, lever_lo, lever_hi;
  explicit PairColumns(Results& r)
      : touching(r.touching.data()),
        history(r.history.data()),
        fx(r.fx.data()),
        fy(r.fy.data()),
        fz(r.fz.data()),
        tx(r.torque[0].data()),
        ty(r.torque[1].data()),
        tz(r.torque[2].data()),
        half_energy(r.half_energy.data()),
        nx(r.normal[0].data()),
        ny(r.normal[1].data()),
        nz(r.normal[2].data()),
        lever_lo(r.lever_lo.data()),
        lever_hi(r.lever_hi.data()) {}
};

// The probe quantities of a recording pass (all null on other passes).
struct RecordColumns {
  WriteColumn<double> energy = nullptr;
  WriteColumn<std::int32_t> contacts = nullptr;
  WriteColumn<double> e0 = nullptr, e1 = nullptr, e2 = nullptr, e3 = nullptr, e4 = nullptr,
                      e5 = nullptr;
  explicit RecordColumns(ContactRecord* record) {
    if (!record) return;
    energy = record->energy.data(), contacts = record->contacts.data();
    e0 = record->moment[0].data(), e1 = record->moment[1].data(), e2 = record->moment[2].data();
    e3 = record->moment[3].data(), e4 = record->moment[4].data(), e5 = record->moment[5].data();
  }
};

}  // namespace granwave::detail
