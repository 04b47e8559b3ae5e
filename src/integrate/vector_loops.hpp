// Per-target header (force_pass_kernels.cpp): how the force pass's loops are vectorised
// on the SIMD target being compiled. A toggle instead of `#pragma once`, so that every
// target gets its own copy.
#if defined(GRANWAVE_INTEGRATE_VECTOR_LOOPS_HPP) == defined(HWY_TARGET_TOGGLE)
#ifdef GRANWAVE_INTEGRATE_VECTOR_LOOPS_HPP
#undef GRANWAVE_INTEGRATE_VECTOR_LOOPS_HPP
#else
#define GRANWAVE_INTEGRATE_VECTOR_LOOPS_HPP
#endif

#include <hwy/highway.h>

#include "force_columns.hpp"

HWY_BEFORE_NAMESPACE();
namespace granwave::HWY_NAMESPACE::detail {

// The views of force_columns.hpp are the same on every target.
using namespace ::granwave::detail;

// The scalar target is the reference the vector targets are checked against: its loops
// run one contact at a time (`omp simd if (kVectorise)`).
inline constexpr bool kVectorise = HWY_TARGET != HWY_SCALAR;

// Contacts per vector. Measured on an AVX-512 AMD EPYC (docs/performance.md): loops bound
// by their gathers (the frictionless laws' one loop, and the geometry stage of the
// tangential laws) are fastest with 4, the tangential stage with 8. On AVX2 (four
// doubles per register) 8 lanes are two registers per operation.
template <class Law>
inline constexpr int kLanes = Law::TangentialType::is_active ? 8 : 4;
inline constexpr int kGeometryLanes = 4;

}  // namespace granwave::HWY_NAMESPACE::detail
HWY_AFTER_NAMESPACE();

#endif  // per-target toggle
