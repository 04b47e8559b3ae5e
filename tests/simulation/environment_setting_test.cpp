// Sizes read from the environment: whole numbers >= 1 only, anything else the default.
#include "granwave/simulation/environment_setting.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace granwave {
namespace {

constexpr const char* kName = "GRANWAVE_TEST_ENVIRONMENT_SETTING";

TEST(EnvironmentSetting, WholePositiveNumbersOnly) {
  unsetenv(kName);
  EXPECT_EQ(positive_environment_setting(kName, 7), 7);
  setenv(kName, "1009", 1);
  EXPECT_EQ(positive_environment_setting(kName, 7), 1009);
  setenv(kName, "1", 1);
  EXPECT_EQ(positive_environment_setting(kName, 7), 1);
  for (const char* bad : {"", "0", "-3", "12x", "x12", "1.5"}) {
    setenv(kName, bad, 1);
    EXPECT_EQ(positive_environment_setting(kName, 7), 7) << "'" << bad << "'";
  }
  unsetenv(kName);
}

}  // namespace
}  // namespace granwave
