// The run-time choice of the force pass's SIMD target: names, limits and their errors.
#include "granwave/integrate/simd_target.hpp"

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace granwave {
namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

class SimdTarget : public testing::Test {
 protected:
  void TearDown() override {
    hwy::SetSupportedTargetsForTest(0);
    unsetenv(kSimdTargetVariable);
    limit_simd_target("best");
  }
};

TEST_F(SimdTarget, TheScalarReferenceIsAlwaysThereAndLast) {
  const auto compiled = compiled_simd_targets(), supported = supported_simd_targets();
  ASSERT_FALSE(supported.empty());
  EXPECT_EQ(compiled.back(), "scalar");
  EXPECT_EQ(supported.back(), "scalar");
  for (const auto& name : supported) EXPECT_TRUE(contains(compiled, name)) << name;
#if defined(__x86_64__)
  // What the build must contain on x86-64, whatever the build machine's CPU.
  for (const char* name : {"avx512", "avx2", "sse4"}) EXPECT_TRUE(contains(compiled, name)) << name;
#endif
}

TEST_F(SimdTarget, TheBestSupportedTargetRunsByDefault) {
  EXPECT_EQ(active_simd_target(), supported_simd_targets().front());
}

TEST_F(SimdTarget, ALimitSelectsEachTargetAndBestLiftsIt) {
  const auto supported = supported_simd_targets();
  for (auto it = supported.rbegin(); it != supported.rend(); ++it) {
    limit_simd_target(*it);
    EXPECT_EQ(active_simd_target(), *it);
    // A limit hides the better targets from the dispatch, not from this list, and asking
    // for the list keeps the limit (Highway 1.0's SupportedTargets() drops it).
    EXPECT_EQ(supported_simd_targets(), supported);
    EXPECT_EQ(active_simd_target(), *it);
  }
  limit_simd_target("best");
  EXPECT_EQ(active_simd_target(), supported.front());
}

#if defined(__x86_64__)
// On a CPU without AVX-512 (mocked): a limit must not make avx512 look supported, and
// avx512 must be refused, before and after a limit.
TEST_F(SimdTarget, ACpuWithoutAvx512NeverLooksAsIfItHadIt) {
  hwy::SetSupportedTargetsForTest(HWY_AVX2 | HWY_SSE4 | HWY_SCALAR);
  const std::vector<std::string> avx2_cpu{"avx2", "sse4", "scalar"};
  EXPECT_EQ(supported_simd_targets(), avx2_cpu);
  EXPECT_EQ(active_simd_target(), "avx2");
  EXPECT_THROW(limit_simd_target("avx512"), std::invalid_argument);
  limit_simd_target("scalar");
  EXPECT_EQ(supported_simd_targets(), avx2_cpu);
  EXPECT_EQ(active_simd_target(), "scalar");
  EXPECT_THROW(limit_simd_target("avx512"), std::invalid_argument);
  limit_simd_target("best");
  EXPECT_EQ(active_simd_target(), "avx2");
  hwy::SetSupportedTargetsForTest(0);  // the real CPU again
}
#endif

TEST_F(SimdTarget, UnknownOrUnsupportedNamesAreRefusedWithTheChoices) {
  const std::string before = active_simd_target();
  try {
    limit_simd_target("avx1024");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("\"avx1024\""), std::string::npos) << what;
    for (const auto& name : supported_simd_targets())
      EXPECT_NE(what.find(name), std::string::npos) << what;
  }
  EXPECT_EQ(active_simd_target(), before);
  for (const auto& name : compiled_simd_targets()) {
    if (!contains(supported_simd_targets(), name)) {
      EXPECT_THROW(limit_simd_target(name), std::invalid_argument) << name;
    }
  }
}

TEST_F(SimdTarget, TheEnvironmentVariableLimitsAndItsErrorNamesIt) {
  setenv(kSimdTargetVariable, "scalar", 1);
  limit_simd_target_from_environment();
  EXPECT_EQ(active_simd_target(), "scalar");
  setenv(kSimdTargetVariable, "", 1);  // empty: no limit asked, the last one stays
  limit_simd_target_from_environment();
  EXPECT_EQ(active_simd_target(), "scalar");
  setenv(kSimdTargetVariable, "fast", 1);
  try {
    limit_simd_target_from_environment();
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("GRANWAVE_SIMD=fast: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace granwave
