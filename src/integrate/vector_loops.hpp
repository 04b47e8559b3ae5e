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

// Contacts per vector (docs/performance.md, "SIMD targets chosen at run time"). On the
// AMD EPYC of these measurements a 512-bit square root or division costs what a 256-bit
// one does, so AVX-512 runs the frictionless laws' loop at 8 contacts per vector (7-15 %
// faster than 4 in 2026-12); on AVX2 and SSE4 (16 registers) 4 stay best for it. The
// tangential stage takes 8 everywhere (on AVX2, two registers per value: 4 measured no
// faster), the gather-bound geometry stage 4.
template <class Law>
inline constexpr int kLanes = Law::TangentialType::is_active || HWY_TARGET == HWY_AVX3 ? 8 : 4;
inline constexpr int kGeometryLanes = 4;

}  // namespace granwave::HWY_NAMESPACE::detail
HWY_AFTER_NAMESPACE();

#endif  // per-target toggle
