// The progress line's durations: whole units, never a rounded-up minute (108 s once printed as
// "2 min 48 s").

#include "io/progress.hpp"

#include <gtest/gtest.h>

namespace freshflow::io {
namespace {

TEST(Progress, DurationsSplitWholeSecondsIntoMinutesAndHours) {
  EXPECT_EQ(duration_text(7.4), "7 s");
  EXPECT_EQ(duration_text(59.6), "1 min 00 s");
  EXPECT_EQ(duration_text(108.03), "1 min 48 s");
  EXPECT_EQ(duration_text(3599.7), "1 h 00 min");
  EXPECT_EQ(duration_text(2 * 3600 + 5 * 60 + 10), "2 h 05 min");
  EXPECT_EQ(duration_text(5 * 3600 - 20), "5 h 00 min");
}

}  // namespace
}  // namespace freshflow::io
