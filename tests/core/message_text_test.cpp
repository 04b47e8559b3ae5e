#include "granwave/core/message_text.hpp"

#include <gtest/gtest.h>

namespace granwave {
namespace {

TEST(CountText, OneIsSingularEverythingElsePlural) {
  EXPECT_EQ(count_text(1, "realization"), "1 realization");
  EXPECT_EQ(count_text(0, "realization"), "0 realizations");
  EXPECT_EQ(count_text(16, "realization"), "16 realizations");
  EXPECT_EQ(count_text(1, "DOF"), "1 DOF");
  EXPECT_EQ(count_text(2, "matrix", "matrices"), "2 matrices");
  EXPECT_EQ(count_text(-1, "step"), "-1 steps");
}

TEST(DurationText, SecondsMinutesHours) {
  EXPECT_EQ(duration_text(0.42), "0.4 s");
  EXPECT_EQ(duration_text(12.1), "12 s");
  EXPECT_EQ(duration_text(59.4), "59 s");
  EXPECT_EQ(duration_text(160.0), "2 min 40 s");
  EXPECT_EQ(duration_text(3599.4), "59 min 59 s");
  EXPECT_EQ(duration_text(3600.0 * 3 + 5 * 60 + 20), "3 h 05 min");
  EXPECT_EQ(duration_text(-1.0), "?");
}

}  // namespace
}  // namespace granwave
