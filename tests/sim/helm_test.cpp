// ctest-labels: unit
// The helm stage (sim/helm.h): schedule, zig-zag pilot and manual override, in the order
// `seaway run` and `seaway drive` both use.
#include "sim/helm.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ocean/angles.h"
#include "sim/scenario.h"

namespace seaway::sim {
namespace {

using ocean::deg_to_rad;

ControlCommand at(double t, std::optional<double> rpm, std::optional<double> rudder) {
  ControlCommand c;
  c.t_s = t;
  c.shaft_rpm = rpm;
  c.rudder_rad = rudder;
  return c;
}

Manoeuvre zigzag_10_10(double start_s) {
  Manoeuvre m;
  m.type = ManoeuvreType::kZigZag;
  m.start_s = start_s;
  m.rudder_rad = deg_to_rad(10);
  m.switch_rad = deg_to_rad(10);
  m.to_starboard = true;
  return m;
}

TEST(Helm, SettleAppliesTheCommandsDueAtTheStartOnly) {
  engine::Controls c0;
  c0.shaft_rpm = 50;
  Helm h(c0, {at(0, 80, std::nullopt), at(10, 90, std::nullopt)}, Manoeuvre{}, 0.0);
  EXPECT_EQ(h.settle(0.0).shaft_rpm, 80);
  EXPECT_FALSE(h.command(0.0));  // already applied
  EXPECT_FALSE(h.command(9.9));
  EXPECT_TRUE(h.command(10.0));
  EXPECT_EQ(h.controls().shaft_rpm, 90);
  EXPECT_FALSE(h.command(11.0));
}

TEST(Helm, ThePilotOverridesTheRudderFromItsStartAndReversesAtPsi) {
  // the schedule sets the rudder at 1 s; the 10/10 zig-zag takes it over at 5 s
  Helm h(engine::Controls{}, {at(1, std::nullopt, 0.05)}, zigzag_10_10(5), deg_to_rad(350));
  EXPECT_TRUE(h.has_pilot());
  EXPECT_TRUE(h.command(1.0));
  EXPECT_DOUBLE_EQ(h.controls().rudder_rad, 0.05);
  EXPECT_FALSE(h.command(4.0));  // before the pilot starts: the schedule's rudder stays
  // 5 s: 10° to starboard (rudder_rad < 0)
  EXPECT_TRUE(h.command(5.0));
  EXPECT_NEAR(h.controls().rudder_rad, -deg_to_rad(10), 1e-15);
  EXPECT_FALSE(h.command(5.1));  // unchanged: no change reported
  // the ship swings to starboard through north (350° → 359° → 0.5° → 359.9°+…): the heading is
  // unwrapped, so the 10° change is seen at 360° (0°), not as a 350° jump
  h.observe(deg_to_rad(359));
  EXPECT_FALSE(h.command(6.0));
  EXPECT_NEAR(h.heading(), deg_to_rad(359), 1e-12);
  h.observe(deg_to_rad(0.5));
  EXPECT_NEAR(h.heading(), deg_to_rad(360.5), 1e-12);
  EXPECT_TRUE(h.command(7.0));  // 10.5° to starboard of 350°: reverse to port
  EXPECT_NEAR(h.controls().rudder_rad, deg_to_rad(10), 1e-15);
  // back to port past 340°: reverse again
  h.observe(deg_to_rad(345));
  EXPECT_FALSE(h.command(8.0));
  h.observe(deg_to_rad(339.9));
  EXPECT_TRUE(h.command(9.0));
  EXPECT_NEAR(h.controls().rudder_rad, -deg_to_rad(10), 1e-15);
}

TEST(Helm, ManualOverrideStopsScheduleAndPilot) {
  Helm h(engine::Controls{}, {at(1, 100, std::nullopt), at(20, 10, 0.3)}, zigzag_10_10(5), 0.0);
  EXPECT_TRUE(h.command(1.0));
  engine::Controls mine = h.controls();
  mine.rudder_rad = deg_to_rad(-20);
  h.take(mine);
  EXPECT_TRUE(h.manual());
  for (double t : {5.0, 6.0, 20.0, 30.0}) {
    h.observe(deg_to_rad(30));  // far past ψ: the pilot would have reversed
    EXPECT_FALSE(h.command(t)) << t;
  }
  EXPECT_EQ(h.controls().shaft_rpm, 100);
  EXPECT_NEAR(h.controls().rudder_rad, deg_to_rad(-20), 1e-15);
  EXPECT_EQ(h.settle(30.0).shaft_rpm, 100);  // settle leaves a manual helm alone too
}

TEST(Helm, WithoutManoeuvreOrScheduleNothingChanges) {
  engine::Controls c;
  c.shaft_rpm = 70;
  Helm h(c, {}, Manoeuvre{}, 1.0);
  EXPECT_FALSE(h.has_pilot());
  for (double t = 0; t < 10; t += 1) {
    h.observe(1.0 + 0.1 * t);
    EXPECT_FALSE(h.command(t));
  }
  EXPECT_EQ(h.controls().shaft_rpm, 70);
  EXPECT_NEAR(h.heading(), 1.9, 1e-12);
}

}  // namespace
}  // namespace seaway::sim
