// ctest-labels: unit physics
// `seaway drive`'s fleet, headless (apps/drive_sim.h): the helm commands only the selected
// vessel (the others keep their scenario schedules), a spawned vessel appears clear of the
// others and floats at its calm-water equilibrium while the world runs, the controllable-pitch
// helm changes thrust through P/D at constant shaft speed, and RAO traffic comes from the
// scenario's "model": "rao" vessels.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "apps/drive_sim.h"
#include "config/hull_json.h"
#include "config/scenario_json.h"
#include "core/error.h"
#include "ocean/angles.h"
#include "sim/runner.h"

namespace seaway::apps {
namespace {

sim::Scenario scenario(const std::string& text) {
  return config::read_scenario(nlohmann::json::parse(text), "t.json", buoyancy::asset_dir());
}

// two ship120s 600 m apart in calm water; "a" orders 10° starboard rudder at t = 5 s
const char* kTwo = R"({
  "world": {"duration_s": 600},
  "vessels": [
    {"name": "a", "hull": "ship120", "heading_deg": 0,
     "schedule": [{"t_s": 5, "rudder_starboard_deg": 10}]},
    {"name": "b", "hull": "ship120", "position_m": [600, 0], "heading_deg": 90},
    {"name": "t", "model": "rao", "hull": "ship120", "position_m": [0, 2000],
     "heading_deg": 180, "speed_m_s": 5}
  ]})";

TEST(DriveFleet, TheHelmMovesOnlyTheSelectedVessel) {
  DriveSim sim(scenario(kTwo));
  ASSERT_EQ(sim.vessel_count(), 2u);
  ASSERT_EQ(sim.traffic().size(), 1u);
  EXPECT_EQ(sim.traffic()[0].name, "t");
  EXPECT_EQ(sim.selected(), 0u);
  sim.select_next();
  EXPECT_EQ(sim.selected(), 1u);
  EXPECT_EQ(sim.sample().vessel, "b");
  sim.set_shaft_rpm(1e9);  // clamped to b's maximum
  sim.set_rudder_rad(-0.3);
  EXPECT_DOUBLE_EQ(sim.shaft_rpm_cmd(), sim.max_rpm());
  EXPECT_TRUE(sim.manual(1));
  EXPECT_FALSE(sim.manual(0));
  sim.step(int(30.0 / sim.substep()));
  // b sped up and turned to starboard (heading > 090); a is still at rest, on its schedule
  const TelemetrySample a = sim.sample(0), b = sim.sample(1);
  EXPECT_GT(b.speed_m_s, 1.0);
  EXPECT_GT(b.shaft_rpm, 0.9 * sim.max_rpm());
  EXPECT_GT(b.heading_deg, 92.0);
  EXPECT_LT(a.speed_m_s, 0.1);
  EXPECT_EQ(a.shaft_rpm_cmd, 0.0);
  EXPECT_NEAR(sim.controls(0).rudder_rad, ocean::deg_to_rad(-10), 1e-12);  // a's scheduled order
  EXPECT_EQ(sim.controls(0).shaft_rpm, 0.0);
  // cycling wraps; reset restores the start and selects the first vessel
  sim.select_next();
  EXPECT_EQ(sim.selected(), 0u);
  sim.select_next(-1);
  EXPECT_EQ(sim.selected(), 1u);
  sim.reset();
  EXPECT_EQ(sim.selected(), 0u);
  EXPECT_FALSE(sim.manual(1));
  EXPECT_EQ(sim.controls(1).shaft_rpm, 0.0);
  EXPECT_THROW(sim.select(2), Error);
}

TEST(DriveFleet, ASpawnedVesselFloatsAtItsEquilibriumClearOfTheOthers) {
  DriveSim sim(scenario(kTwo));
  sim.step(int(2.0 / sim.substep()));  // the world is already running
  const Eigen::Vector3d g0 = sim.vessel_state(0).pose.p_WB;
  const std::size_t k = sim.spawn("box_barge");
  const std::size_t m = sim.spawn("ship120_cpp");
  ASSERT_EQ(sim.vessel_count(), 4u);
  EXPECT_EQ(k, 2u);
  EXPECT_EQ(m, 3u);
  EXPECT_EQ(sim.vessel_name(k), "box_barge_1");
  EXPECT_TRUE(sim.spawned(k));
  EXPECT_FALSE(sim.spawned(0));
  // clear: bounding circles (half the plan diagonal) apart, near the selected vessel
  auto radius = [&](std::size_t i) {
    const Eigen::Vector3d e = sim.vessel_hull(i).extent_m();
    return 0.5 * std::hypot(e.x(), e.y());
  };
  for (std::size_t i = 0; i < sim.vessel_count(); ++i)
    for (std::size_t j = i + 1; j < sim.vessel_count(); ++j) {
      const double d =
          (sim.vessel_state(i).pose.p_WB - sim.vessel_state(j).pose.p_WB).head<2>().norm();
      EXPECT_GT(d, radius(i) + radius(j)) << i << " " << j;
    }
  EXPECT_LT((sim.vessel_state(k).pose.p_WB - g0).head<2>().norm(), 400.0);
  // its equilibrium in the world's water, the selected vessel's heading
  sim::VesselSpec spec;
  spec.hull = std::make_shared<buoyancy::Hull>(config::load_hull("box_barge"));
  const Pose eq = sim::initial_pose(spec, sim.field()->options().density_kg_m3, 9.81);
  EXPECT_NEAR(sim.vessel_state(k).pose.p_WB.z(), eq.p_WB.z(), 1e-9);
  EXPECT_NEAR(ocean::wrap_pi(ocean::compass_heading_of(sim.vessel_state(k).pose.R_WB)), 0.0, 1e-9);
  // 20 s later (calm water): still floating there, level, at rest
  sim.step(int(20.0 / sim.substep()));
  for (std::size_t i : {k, m}) {
    sim.select(i);
    const TelemetrySample s = sim.sample();
    EXPECT_EQ(s.vessel, sim.vessel_name(i));
    EXPECT_LT(std::abs(s.heave_m), 0.02) << s.vessel;  // [m]
    EXPECT_LT(std::abs(s.roll_deg), 0.2) << s.vessel;
    EXPECT_LT(std::abs(s.pitch_deg), 0.2) << s.vessel;
    EXPECT_LT(s.speed_m_s, 0.05) << s.vessel;
  }
  // selectable and drivable
  sim.select(k);
  EXPECT_EQ(sim.hull().name, "box_barge");
  EXPECT_THROW(sim.spawn("no_such_hull"), Error);
  EXPECT_EQ(sim.vessel_count(), 4u);
  sim.reset();
  EXPECT_EQ(sim.vessel_count(), 2u);  // spawned vessels go with a reset
}

TEST(DriveFleet, EveryBundledHullCanBeSpawnedAndFloats) {
  DriveSim sim(scenario(kTwo));
  std::vector<std::size_t> spawned;
  for (const std::string& h : buoyancy::bundled_hulls()) spawned.push_back(sim.spawn(h));
  sim.step(int(10.0 / sim.substep()));
  for (std::size_t i : spawned) {
    const TelemetrySample s = sim.sample(i);
    EXPECT_LT(std::abs(s.heave_m), 0.02) << s.vessel;  // calm water: at rest where it appeared
    EXPECT_LT(std::abs(s.roll_deg), 0.2) << s.vessel;
    EXPECT_LT(std::abs(s.pitch_deg), 0.2) << s.vessel;
    sim.select(i);
    const HullPose g = sim.ghost_pose();  // a ghost, or the vessel itself when none
    EXPECT_TRUE(g.p_WH.allFinite()) << s.vessel;
  }
}

TEST(DriveFleet, TheCppHelmChangesThrustThroughPitchAtConstantShaftSpeed) {
  DriveSim sim(scenario(R"({
    "world": {"duration_s": 600},
    "vessels": [{"name": "c", "hull": "ship120_cpp", "heading_deg": 0, "speed_m_s": 5,
                 "controls": {"shaft_rpm": 120, "pitch_ratio": 0.7}}]})"));
  ASSERT_TRUE(sim.controllable_pitch());
  EXPECT_DOUBLE_EQ(sim.min_pitch_ratio(), 0.5);
  EXPECT_DOUBLE_EQ(sim.max_pitch_ratio(), 1.4);
  sim.step(int(2.0 / sim.substep()));
  const TelemetrySample s0 = sim.sample();
  EXPECT_NEAR(s0.pitch_ratio, 0.7, 1e-12);
  EXPECT_NEAR(s0.shaft_rpm, 120.0, 1e-9);
  sim.set_pitch_ratio(1.2);
  EXPECT_DOUBLE_EQ(sim.pitch_ratio_cmd(), 1.2);
  sim.step(int(5.0 / sim.substep()));
  const TelemetrySample s1 = sim.sample();  // halfway: 0.05 P/D per second
  EXPECT_NEAR(s1.pitch_ratio, 0.7 + 0.05 * 5.0, 1e-6);
  sim.step(int(10.0 / sim.substep()));
  const TelemetrySample s2 = sim.sample();
  EXPECT_NEAR(s2.pitch_ratio, 1.2, 1e-9);
  EXPECT_NEAR(s2.shaft_rpm, 120.0, 1e-9);  // the shaft speed did not change
  EXPECT_NEAR(s2.shaft_rpm_cmd, 120.0, 1e-12);
  EXPECT_GT(s2.thrust_kn, 1.5 * s0.thrust_kn);
  EXPECT_GT(s2.speed_m_s, s0.speed_m_s);
  sim.set_pitch_ratio(5.0);  // clamped to the pitch range
  EXPECT_DOUBLE_EQ(sim.pitch_ratio_cmd(), 1.4);
  // a fixed-pitch ship ignores a pitch command
  DriveSim fpp(scenario(R"({"world": {"duration_s": 60},
    "vessels": [{"name": "f", "hull": "ship120", "controls": {"shaft_rpm": 100}}]})"));
  EXPECT_FALSE(fpp.controllable_pitch());
  fpp.set_pitch_ratio(1.2);
  fpp.step(200);
  EXPECT_DOUBLE_EQ(fpp.sample().pitch_ratio, 0.9);
  EXPECT_DOUBLE_EQ(fpp.pitch_ratio_cmd(), 0.9);
}

TEST(DriveFleet, TheDefaultScenarioIsTheDrivingShipWithTraffic) {
  DriveSim sim;
  EXPECT_EQ(sim.scenario().name, "default_drive");
  ASSERT_EQ(sim.vessel_count(), 1u);
  EXPECT_EQ(sim.traffic().size(), 3u);
  EXPECT_NEAR(sim.sample().heading_deg, 30.0, 1e-6);
  EXPECT_NEAR(sim.shaft_rpm_cmd(), 100.0, 1e-12);
  EXPECT_NEAR(sim.sample().shaft_rpm, 100.0, 1e-12);  // settled: under way
  EXPECT_NEAR(sim.sample().speed_m_s, 6.4, 1e-9);
  EXPECT_TRUE(sim.has_ghost());
}

}  // namespace
}  // namespace seaway::apps
