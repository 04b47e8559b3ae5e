// The force pass's two loops (evaluate_items.hpp, gather_forces.hpp) compiled for every
// SIMD target Highway knows on this architecture, and the run-time choice among them:
// foreach_target.h includes this file again once per target, each time inside that
// target's `#pragma GCC target`. The loops are plain C++ that the compiler vectorises
// (`omp simd`), so each copy uses its target's widest registers; the contact laws they
// call are always inlined, and so are compiled into each copy too.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "integrate/force_pass_kernels.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <stdexcept>
#include <type_traits>
#include <variant>

#include "evaluate_items.hpp"
#include "gather_forces.hpp"
#include "granwave/integrate/force_pass.hpp"
#include "kernel_dispatch.hpp"

HWY_BEFORE_NAMESPACE();
namespace granwave::HWY_NAMESPACE {
namespace {

// Sizes the columns the pass writes; values per side take two per item.
template <class Law, bool kRecord>
void resize_results(PairResults& r, std::size_t items) {
  for (auto* v : {&r.fx, &r.fy, &r.fz}) v->resize(items);
  if constexpr (Law::TangentialType::is_active)
    for (auto& t : r.torque) t.resize(2 * items);
  if constexpr (kRecord) {
    for (auto* v : {&r.half_energy, &r.lever_lo, &r.lever_hi}) v->resize(items);
    for (auto& n : r.normal) n.resize(items);
  }
}

template <class Law, bool kRecord>
ForcePassStats force_pass(const Law& law, double dt, ParticleStore& p, const PairPlan& plan,
                          PairResults& r, ContactRecord* record) {
  resize_results<Law, kRecord>(r, plan.items());
  const std::int64_t changes = detail::evaluate_items<Law, kRecord>(law, dt, p, plan, r);
  detail::gather_forces<Law, kRecord>(p, plan, r, record);
  return {changes};
}

}  // namespace

// One std::visit per pass selects the law's instantiation.
ForcePassStats contact_forces(const AnyContactLaw& law, double dt, ParticleStore& p,
                              const PairPlan& plan, PairResults& r, ContactRecord* record) {
  return std::visit(
      [&](const auto& l) {
        using Law = std::decay_t<decltype(l)>;
        return record ? force_pass<Law, true>(l, dt, p, plan, r, record)
                      : force_pass<Law, false>(l, dt, p, plan, r, nullptr);
      },
      law);
}

// Which copy this is: what the dispatch below would run is then known, not inferred.
std::int64_t copy_target() { return HWY_TARGET; }

}  // namespace granwave::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace granwave::detail {

HWY_EXPORT(contact_forces);
HWY_EXPORT(copy_target);

std::int64_t dispatched_simd_target() { return HWY_DYNAMIC_DISPATCH(copy_target)(); }

ForcePassStats dispatch_contact_forces(const AnyContactLaw& law, double dt, ParticleStore& p,
                                       const PairPlan& plan, PairResults& r,
                                       ContactRecord* record) {
  if (r.touching.size() != plan.items())
    throw std::logic_error("force pass: the results do not belong to the pair plan");
  return HWY_DYNAMIC_DISPATCH(contact_forces)(law, dt, p, plan, r, record);
}

}  // namespace granwave::detail
#endif
