// ctest-labels: unit
// Timed control commands: order, partial commands, rudder sign helpers.
#include "sim/schedule.h"

#include <gtest/gtest.h>

#include <cmath>

namespace seaway::sim {
namespace {

TEST(Schedule, AppliesCommandsInTimeOrderAndOnlyTheirFields) {
  ControlCommand a, b, c;
  a.t_s = 60;
  a.rudder_rad = rudder_starboard_rad(35);
  b.t_s = 10;
  b.shaft_rpm = 120;
  c.t_s = 60;
  c.shaft_rpm = 90;  // same time as a: applied after it (given order)
  Schedule s({a, b, c});
  engine::Controls ctl;
  EXPECT_FALSE(s.advance(5, ctl));
  EXPECT_TRUE(s.advance(10, ctl));
  EXPECT_EQ(ctl.shaft_rpm, 120);
  EXPECT_EQ(ctl.rudder_rad, 0);
  EXPECT_FALSE(s.advance(59.99, ctl));
  EXPECT_TRUE(s.advance(60, ctl));
  EXPECT_EQ(ctl.shaft_rpm, 90);
  EXPECT_NEAR(ctl.rudder_rad, -35 * M_PI / 180, 1e-15);
  EXPECT_TRUE(std::isnan(ctl.pitch_ratio));
  EXPECT_FALSE(s.advance(1e9, ctl));
}

TEST(Schedule, RudderSignsPortPositive) {
  EXPECT_GT(rudder_port_rad(10), 0);
  EXPECT_LT(rudder_starboard_rad(10), 0);
  EXPECT_DOUBLE_EQ(rudder_port_rad(35), -rudder_starboard_rad(35));
}

}  // namespace
}  // namespace seaway::sim
