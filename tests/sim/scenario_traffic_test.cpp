// ctest-labels: unit
// Scenario keys for drive and snapshot: RAO-driven traffic ("model": "rao") is read into
// Scenario::traffic (run_scenario ignores it) with strict validation, and pitch commands need
// a controllable-pitch propeller (hull keys controllable_pitch, pitch_range, pitch_rate_per_s).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "config/hull_json.h"
#include "config/scenario_json.h"
#include "core/error.h"
#include "engine/actuators.h"
#include "sim/runner.h"
#include "sim/scenario.h"

namespace seaway::sim {
namespace {

nlohmann::json base() {
  return nlohmann::json::parse(R"({"world": {"duration_s": 2},
    "vessels": [{"name": "a", "hull": "box_barge"},
                {"name": "t", "model": "rao", "hull": "ship120", "position_m": [500, 0],
                 "heading_deg": 90, "speed_m_s": 4}]})");
}

std::string error_of(const nlohmann::json& j) {
  try {
    config::read_scenario(j, "s.json", buoyancy::asset_dir());
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScenarioTraffic, RaoVesselsAreTrafficAndRunIgnoresThem) {
  const Scenario s = config::read_scenario(base(), "s.json", buoyancy::asset_dir());
  ASSERT_EQ(s.vessels.size(), 1u);
  ASSERT_EQ(s.traffic.size(), 1u);
  EXPECT_EQ(s.traffic[0].name, "t");
  EXPECT_EQ(s.traffic[0].model, MotionModel::kRao);
  EXPECT_EQ(s.vessels[0].model, MotionModel::kPhysics);
  EXPECT_EQ(s.traffic[0].x_m, 500.0);
  EXPECT_NEAR(s.traffic[0].heading_rad, M_PI / 2, 1e-15);
  EXPECT_EQ(s.traffic[0].speed_m_s, 4.0);
  const RunResult r = run_scenario(s);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.vessels.size(), 1u);
  EXPECT_EQ(r.vessels[0].name, "a");
  EXPECT_NO_THROW(config::load_scenario("default_drive"));
}

TEST(ScenarioTraffic, BadTrafficAndPitchKeysAreOneLineErrors) {
  struct Case {
    std::function<void(nlohmann::json&)> edit;
    std::string message;
  };
  const std::vector<Case> cases = {
      {[](auto& j) { j["vessels"][1]["model"] = "kinematic"; },
       "s.json: vessels[1].model: expected \"physics\" or \"rao\""},
      {[](auto& j) {
         j["vessels"][1]["controls"] = {{"shaft_rpm", 1}};
       },
       "s.json: vessels[1].controls: not for a RAO-driven vessel"},
      {[](auto& j) { j["vessels"][1]["speed_m_s"] = -1; },
       "s.json: vessels[1].speed_m_s: must be >= 0 for a RAO-driven vessel"},
      {[](auto& j) { j["vessels"][0]["model"] = "rao"; },
       "s.json: vessels: needs at least one physics vessel"},
      {[](auto& j) { j["vessels"][1]["name"] = "a"; }, "duplicate vessel name 'a'"},
      {[](auto& j) {
         j["expect"] = {{{"metric", "final_x_m"}, {"vessel", "t"}, {"value", 0}, {"tolerance", 1}}};
       },
       "s.json: expect[0].vessel: 't' is RAO-driven traffic"},
      {[](auto& j) {
         j["vessels"][0]["controls"] = {{"pitch_ratio", 1.0}};
       },
       "s.json: vessels[0].controls.pitch_ratio: the hull 'box_barge' has no controllable-pitch"},
      {[](auto& j) {
         j["vessels"][0]["hull"] = "ship120_cpp";
         j["vessels"][0]["schedule"] = {{{"t_s", 1}, {"pitch_ratio", 1.6}}};
       },
       "s.json: vessels[0].schedule[0].pitch_ratio: 1.600000 is outside the propeller's "
       "pitch_range"},
  };
  for (const auto& c : cases) {
    nlohmann::json j = base();
    c.edit(j);
    const std::string msg = error_of(j);
    EXPECT_NE(msg.find(c.message), std::string::npos) << msg << "\n  wanted: " << c.message;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(ScenarioTraffic, HullPitchKeysAreValidated) {
  nlohmann::json h = nlohmann::json::parse(R"({"geometry": {"generator": "box", "length_m": 10,
    "beam_m": 4, "depth_m": 2}, "float_at_draft_m": 1, "kg_m": 0.8,
    "actuators": [{"type": "propeller", "position_m": [-5, 0, 0.5], "diameter_m": 1,
                   "max_rpm": 300}]})");
  auto err = [&](const nlohmann::json& j) -> std::string {
    try {
      config::read_vessel(j, "h.json", ".");
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  };
  {
    const engine::VesselDesign v = config::read_vessel(h, "h.json", ".");
    EXPECT_FALSE(v.actuators.propellers[0].controllable_pitch);
    EXPECT_FALSE(engine::Actuators(v.hull, v.actuators).controllable_pitch());
  }
  nlohmann::json j = h;
  j["actuators"][0]["pitch_range"] = {0.6, 1.2};
  EXPECT_NE(err(j).find("pitch_range: only for a controllable-pitch propeller"), std::string::npos)
      << err(j);
  j["actuators"][0]["controllable_pitch"] = true;
  j["actuators"][0]["pitch_ratio"] = 1.3;
  EXPECT_NE(err(j).find("pitch_ratio: the initial P/D must lie in pitch_range"), std::string::npos)
      << err(j);
  j["actuators"][0]["pitch_ratio"] = 1.0;
  const engine::VesselDesign cpp = config::read_vessel(j, "h.json", ".");
  EXPECT_TRUE(cpp.actuators.propellers[0].controllable_pitch);
  EXPECT_DOUBLE_EQ(cpp.actuators.propellers[0].min_pitch_ratio, 0.6);
  EXPECT_DOUBLE_EQ(cpp.actuators.propellers[0].max_pitch_ratio, 1.2);
  EXPECT_TRUE(engine::Actuators(cpp.hull, cpp.actuators).controllable_pitch());
  j["actuators"][0]["pitch_range"] = {0.2, 1.2};
  EXPECT_NE(err(j).find("must satisfy 0.5 <= min < max <= 1.4"), std::string::npos) << err(j);
  // the actuator clamps a command to the range and moves at pitch_rate_per_s
  j["actuators"][0]["pitch_range"] = {0.6, 1.2};
  j["actuators"][0]["pitch_rate_per_s"] = 0.1;
  const engine::VesselDesign fast = config::read_vessel(j, "h.json", ".");
  engine::Actuators act(fast.hull, fast.actuators);
  engine::Controls c;
  c.shaft_rpm = 200;
  c.pitch_ratio = 3.0;
  for (int i = 0; i < 100; ++i) act.update(c, 0.01);  // 1 s
  EXPECT_NEAR(act.propellers()[0].pitch_ratio, 1.1, 1e-9);
  for (int i = 0; i < 200; ++i) act.update(c, 0.01);
  EXPECT_NEAR(act.propellers()[0].pitch_ratio, 1.2, 1e-12);
}

}  // namespace
}  // namespace seaway::sim
