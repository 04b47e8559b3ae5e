#pragma once
// Which SIMD target the force pass runs on. The pass is compiled for several
// (force_pass_kernels.cpp) and, by default, runs the best one the CPU has; a lower one can
// be forced, by name, for comparisons and for CPUs whose wide vectors slow the clock. All
// targets give the same bits.
//
// Names: "avx512", "avx2", "sse4" and "scalar" on x86-64 ("scalar" evaluates one contact
// at a time: the reference), Highway's lower-case target names elsewhere ("neon", "sve").
#include <string>
#include <string_view>
#include <vector>

namespace granwave {

// The environment variable that limits the target (GRANWAVE_SIMD=avx2).
inline constexpr const char* kSimdTargetVariable = "GRANWAVE_SIMD";

// The targets compiled into this binary, best first.
std::vector<std::string> compiled_simd_targets();

// Those of them this CPU can run, best first.
std::vector<std::string> supported_simd_targets();

// The target the next force pass runs on.
std::string active_simd_target();

// From now on, the force pass runs on `name` (a target this CPU supports) instead of
// anything better; "best" lifts the limit. Throws std::invalid_argument listing the
// supported names otherwise.
void limit_simd_target(std::string_view name);

// limit_simd_target(value of GRANWAVE_SIMD), if the variable is set and not empty. Its
// error message names the variable.
void limit_simd_target_from_environment();

}  // namespace granwave
