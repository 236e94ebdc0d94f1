// ctest-labels: unit
// The strip charts' axis limit (apps/drive_panels.h): the smallest of 1, 2, 2.5, 5 × 10^k not
// below the largest value, so the written axis values are short and round.
#include "apps/drive_panels.h"

#include <gtest/gtest.h>

namespace seaway::apps {
namespace {

TEST(DrivePanels, NiceCeiling) {
  EXPECT_DOUBLE_EQ(nice_ceiling(0.5), 0.5);
  EXPECT_DOUBLE_EQ(nice_ceiling(0.51), 1.0);
  EXPECT_DOUBLE_EQ(nice_ceiling(1.0), 1.0);
  EXPECT_DOUBLE_EQ(nice_ceiling(1.3), 2.0);
  EXPECT_DOUBLE_EQ(nice_ceiling(2.2), 2.5);
  EXPECT_DOUBLE_EQ(nice_ceiling(3.0), 5.0);
  EXPECT_DOUBLE_EQ(nice_ceiling(7.0), 10.0);
  EXPECT_DOUBLE_EQ(nice_ceiling(0.012), 0.02);
  EXPECT_DOUBLE_EQ(nice_ceiling(140.0), 200.0);
  EXPECT_DOUBLE_EQ(nice_ceiling(0.0), 0.0);
  EXPECT_DOUBLE_EQ(nice_ceiling(-3.0), 0.0);
  for (double x = 0.001; x < 1e4; x *= 1.37) {
    const double c = nice_ceiling(x);
    EXPECT_GE(c, x * (1 - 1e-12)) << x;
    EXPECT_LE(c, 2.0 * x) << x;  // never more than twice the value
  }
}

}  // namespace
}  // namespace seaway::apps
