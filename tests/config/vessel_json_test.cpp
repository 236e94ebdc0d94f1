// ctest-labels: unit
// Hull files as vessel designs (config::load_vessel, engine/vessel_design.h): the propellers
// and rudders come beside the hull, config::load_hull is the same hull without them, and a bad
// actuator is one error line naming the file and the key whichever of the two reads it.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "buoyancy/hull.h"
#include "config/hull_json.h"
#include "core/error.h"
#include "engine/vessel_design.h"
#include "tests/support/scratch.h"

namespace seaway::config {
namespace {

TEST(VesselJson, ShipsHaveOnePropellerAndOneRudderTheOthersNone) {
  const engine::VesselDesign ship = load_vessel("ship120");
  ASSERT_EQ(ship.actuators.propellers.size(), 1u);
  ASSERT_EQ(ship.actuators.rudders.size(), 1u);
  const engine::PropellerSpec& p = ship.actuators.propellers[0];
  EXPECT_FALSE(p.controllable_pitch);
  EXPECT_GT(p.diameter_m, 0.0);
  EXPECT_GT(p.max_rpm, 0.0);
  EXPECT_LT(p.position_m.x(), 0.0);  // aft
  EXPECT_GT(ship.actuators.rudders[0].area_m2, 0.0);
  const engine::VesselDesign cpp = load_vessel("ship120_cpp");
  ASSERT_EQ(cpp.actuators.propellers.size(), 1u);
  EXPECT_TRUE(cpp.actuators.propellers[0].controllable_pitch);
  EXPECT_EQ(cpp.actuators.rudders.size(), 1u);
  for (const char* name : {"box_barge", "hemisphere", "wigley1", "wigley3"})
    EXPECT_TRUE(load_vessel(name).actuators.empty()) << name;
}

TEST(VesselJson, LoadHullIsTheVesselsHull) {
  for (const std::string& n : buoyancy::bundled_hulls()) {
    const buoyancy::Hull h = load_hull(n);
    const engine::VesselDesign v = load_vessel(n);
    EXPECT_EQ(h.name, v.hull.name) << n;
    EXPECT_EQ(h.source, v.hull.source) << n;
    EXPECT_EQ(h.mass_kg, v.hull.mass_kg) << n;
    EXPECT_EQ(h.cg_H, v.hull.cg_H) << n;
    EXPECT_EQ(h.gyradius_m, v.hull.gyradius_m) << n;
    EXPECT_EQ(h.added_mass, v.hull.added_mass) << n;
    EXPECT_EQ(h.mesh_H.vertices.size(), v.hull.mesh_H.vertices.size()) << n;
  }
}

TEST(VesselJson, BadActuatorIsOneLineFromEitherReader) {
  const std::filesystem::path dir = testing::scratch_dir("vessel_json_test");
  auto error_of = [&](const std::string& actuator, bool hull_only) -> std::string {
    const std::filesystem::path p = dir / "bad.json";
    std::ofstream(p) << R"({"geometry": {"generator": "box"}, "mass_kg": 100, "actuators": [)" +
                            actuator + "]}";
    try {
      if (hull_only) {
        (void)load_hull(p.string());
      } else {
        (void)load_vessel(p.string());
      }
    } catch (const Error& e) {
      const std::string msg = e.what();
      const std::string prefix = p.string() + ": ";
      EXPECT_EQ(msg.rfind(prefix, 0), 0u) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      return msg.substr(prefix.size());
    }
    return "(no error)";
  };
  const std::pair<const char*, const char*> cases[] = {
      {R"({"type": "propeller", "position_m": [-1, 0, 0.2], "diameter_m": -1, "max_rpm": 100})",
       "actuators[0]: diameter_m: must be positive, got -1.000000"},
      {R"({"type": "propeller", "position_m": [-1, 0, 0.2], "diameter_m": 0.3, "max_rpm": 100,
           "blades": 9})",
       "actuators[0]: blades: must be in [2, 7] (B-series)"},
      {R"({"type": "rudder", "position_m": [-1, 0, 0.2], "area_m2": 0.2, "span_m": 0.4,
           "chord_m": 1})",
       "actuators[0]: chord_m: unknown key"},
      {R"({"type": "thruster"})",
       "actuators[0]: type: unknown actuator type 'thruster' (propeller, rudder)"},
  };
  for (const auto& [actuator, want] : cases)
    for (bool hull_only : {false, true})
      EXPECT_EQ(error_of(actuator, hull_only), want) << actuator << " hull_only " << hull_only;
}

}  // namespace
}  // namespace seaway::config
