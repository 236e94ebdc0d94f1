// ctest-labels: physics slow
// The bundled ship120 against the IMO MSC.137(76) criteria (assets/reference/README.md), run
// from its physics through the bundled scenarios (assets/scenarios/ship120_*.json; the turning
// circle, 10/10 zig-zag and stopping in assets/scenarios/regress/): service speed at full
// power with Fn < 0.35, 35° turning circle (advance ≤ 4.5 L, tactical diameter
// ≤ 5 L), 10/10 zig-zag (first overshoot ≤ 5 + ½ L/V for 10 ≤ L/V < 30 s, second ≤
// 17.5 + 0.75 L/V; 10° heading change within 2.5 L), 20/20 (first ≤ 25°) and the crash stop
// (track reach ≤ 15 L). About 1,500 s simulated at 200 Hz: ~1.5 minutes on one core.
#include <gtest/gtest.h>

#include <cmath>

#include "config/scenario_json.h"
#include "sim/runner.h"

namespace seaway::sim {
namespace {

VesselResult run(const char* name) {
  // the hull's strip-theory database comes with the scenario's vessel, as in seaway run
  const RunResult r = run_scenario(config::load_scenario(name));
  EXPECT_TRUE(r.ok) << r.error;
  return r.vessels.at(0);
}

double imo_10_10_first(double l_over_v) {
  if (l_over_v < 10) return 10;
  if (l_over_v < 30) return 5 + 0.5 * l_over_v;
  return 20;
}
double imo_10_10_second(double l_over_v) {
  if (l_over_v < 10) return 25;
  if (l_over_v < 30) return 17.5 + 0.75 * l_over_v;
  return 40;
}

TEST(Ship120, ServiceSpeedAtFullPower) {
  const VesselResult v = run("ship120_calm_full_power");
  const double u = v.metric("final_speed_m_s");
  EXPECT_GT(u, 7.0);  // a plausible service speed for a 120 m cargo ship: 14–20 kn
  EXPECT_LT(u, 10.3);
  EXPECT_LT(v.metric("froude_number"), 0.35);
  std::printf("service speed %.3f m/s (%.2f kn), Fn %.3f\n", u, u / 0.514444,
              v.metric("froude_number"));
}

TEST(Ship120, TurningCircleMeetsImo) {
  const VesselResult v = run("ship120_turning_circle");
  EXPECT_LE(v.metric("advance_L"), 4.5);
  EXPECT_LE(v.metric("tactical_diameter_L"), 5.0);
  EXPECT_GT(v.metric("tactical_diameter_L"), 1.5);  // not implausibly tight
  std::printf("advance %.3f L, tactical diameter %.3f L\n", v.metric("advance_L"),
              v.metric("tactical_diameter_L"));
}

TEST(Ship120, ZigZag1010MeetsImo) {
  const VesselResult v = run("ship120_zigzag_10_10");
  const double lv = v.metric("L_over_V_s");
  EXPECT_LE(v.metric("first_overshoot_deg"), imo_10_10_first(lv));
  EXPECT_LE(v.metric("second_overshoot_deg"), imo_10_10_second(lv));
  EXPECT_LE(v.metric("initial_turning_L"), 2.5);
  std::printf("10/10: first %.2f deg, second %.2f deg, L/V %.2f s, initial turning %.2f L\n",
              v.metric("first_overshoot_deg"), v.metric("second_overshoot_deg"), lv,
              v.metric("initial_turning_L"));
}

TEST(Ship120, ZigZag2020MeetsImo) {
  const VesselResult v = run("ship120_zigzag_20_20");
  EXPECT_LE(v.metric("first_overshoot_deg"), 25.0);
  EXPECT_FALSE(std::isnan(v.metric("second_overshoot_deg")));
  std::printf("20/20: first %.2f deg, second %.2f deg\n", v.metric("first_overshoot_deg"),
              v.metric("second_overshoot_deg"));
}

TEST(Ship120, StoppingMeetsImo) {
  const VesselResult v = run("ship120_stopping");
  EXPECT_LE(v.metric("track_reach_L"), 15.0);
  std::printf("stopping: track reach %.2f L, head reach %.0f m, %.0f s\n",
              v.metric("track_reach_L"), v.metric("head_reach_m"), v.metric("stop_time_s"));
}

}  // namespace
}  // namespace seaway::sim
