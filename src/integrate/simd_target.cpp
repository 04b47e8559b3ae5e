#include "granwave/integrate/simd_target.hpp"

#include <hwy/highway.h>
#include <hwy/targets.h>

#include <atomic>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "kernel_dispatch.hpp"

// Compiled with the same HWY_DISABLED_TARGETS as force_pass_kernels.cpp (the whole
// integrate layer is), so HWY_TARGETS here is the set of copies it holds.
namespace granwave {
namespace {

std::string target_name(std::int64_t target) {
  switch (target) {
    case HWY_AVX3:
      return "avx512";
    case HWY_AVX2:
      return "avx2";
    case HWY_SSE4:
      return "sse4";
    case HWY_SCALAR:
    case HWY_EMU128:
      return "scalar";
    default: {
      std::string name = hwy::TargetName(target);
      for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return name;
    }
  }
}

// Highway's bits: a lower bit is a better target.
std::vector<std::string> names_of(std::int64_t targets) {
  std::vector<std::string> names;
  for (std::int64_t bits = targets; bits != 0; bits &= bits - 1)
    names.push_back(target_name(bits & -bits));
  return names;
}

// The better targets the last limit_simd_target() hid from the dispatch.
std::atomic<std::int64_t> hidden_targets{0};

// The targets of this binary that this CPU runs, whatever the limit: asked with the limit
// lifted (the hidden bits include targets the CPU lacks), which is then put back. Highway
// 1.0's SupportedTargets() also re-chooses the dispatch target from the whole CPU;
// DisableTargets() makes the next dispatch choose again, within the limit.
std::int64_t supported_targets() {
  hwy::DisableTargets(0);
  const std::int64_t targets = hwy::SupportedTargets();
  hwy::DisableTargets(hidden_targets.load());
  return targets & HWY_TARGETS;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::vector<std::string> compiled_simd_targets() { return names_of(HWY_TARGETS); }

std::vector<std::string> supported_simd_targets() { return names_of(supported_targets()); }

std::string active_simd_target() { return target_name(detail::dispatched_simd_target()); }

void limit_simd_target(std::string_view name) {
  const std::int64_t supported = supported_targets();
  std::int64_t hide = -1;
  if (name == "best") hide = 0;
  for (std::int64_t bits = supported; bits != 0 && hide < 0; bits &= bits - 1) {
    const std::int64_t target = bits & -bits;
    // Every better target, also those the CPU has but this binary lacks (AVX3_DL): the
    // dispatch would otherwise fall back to the best copy below them.
    if (target_name(target) == name) hide = target - 1;
  }
  if (hide >= 0) {
    hwy::DisableTargets(hide);  // replaces the previous limit
    hidden_targets = hide;
    return;
  }
  throw std::invalid_argument("unknown or unsupported SIMD target \"" + std::string(name) +
                              "\": this CPU and binary support " + joined(names_of(supported)) +
                              ", or best");
}

void limit_simd_target_from_environment() {
  const char* value = std::getenv(kSimdTargetVariable);
  if (!value || !*value) return;
  try {
    limit_simd_target(value);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(kSimdTargetVariable) + "=" + value + ": " + e.what());
  }
}

}  // namespace granwave
