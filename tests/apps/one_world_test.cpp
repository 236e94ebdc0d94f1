// ctest-labels: unit physics
// One way from a scenario to a running World (sim/scenario_world.h, issue 24): every command
// builds the same physics from the same scenario. Checked on the bundled default_drive (ship120
// with its strip-theory database, under way in a JONSWAP sea):
//  - the drive simulation stepped headless and sim::run_scenario (seaway run, regress and
//    snapshot) give bit-identical trajectories for 60 s;
//  - the World of every command — run, drive (also a vessel spawned in drive) and rao's
//    towing tank — gives a hull with a database its radiation and diffraction elements, and
//    reading a hull or a scenario resolves the database into the design (no global hook).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "apps/drive_sim.h"
#include "config/hull_json.h"
#include "config/scenario_json.h"
#include "core/error.h"
#include "sim/runner.h"
#include "sim/scenario_world.h"
#include "sim/towing_tank.h"

namespace seaway::apps {
namespace {

std::vector<std::string> element_names(const engine::World& w, int i) {
  std::vector<std::string> out;
  for (const auto& e : w.model().vessels.at(std::size_t(i))->elements) out.push_back(e->name());
  return out;
}

bool has(const std::vector<std::string>& names, const char* n) {
  return std::find(names.begin(), names.end(), n) != names.end();
}

struct Sample {
  double t;
  Eigen::Vector3d p, v, w;
  Eigen::Matrix3d R;
};

TEST(OneWorld, DriveAndRunGiveBitIdenticalTrajectories) {
  const sim::Scenario s = config::load_scenario("default_drive");
  ASSERT_NE(s.vessels.front().database, nullptr) << "ship120 names a strip-theory database";
  const double T = 60.0;
  const long long n = std::llround(T / s.time_step_s);

  std::vector<Sample> run;
  sim::RunOptions ro;
  ro.duration_s = T;
  ro.on_step = [&](const engine::World& w) {
    const engine::VesselTelemetry st = w.state(0);
    run.push_back({w.time(), st.pose.p_WB, st.twist.v_WB, st.twist.w_WB, st.pose.R_WB});
    return true;
  };
  const sim::RunResult r = sim::run_scenario(s, ro);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(run.size(), std::size_t(n + 1));

  DriveSim sim(s);
  std::size_t k = 0, mismatches = 0;
  for (; k <= std::size_t(n); ++k) {
    if (k > 0) sim.step(1);
    const engine::VesselTelemetry st = sim.vessel_state(0);
    const Sample& a = run[k];
    // exact: the same builder, the same stages, the same order of operations
    if (sim.time() != a.t || st.pose.p_WB != a.p || st.pose.R_WB != a.R || st.twist.v_WB != a.v ||
        st.twist.w_WB != a.w)
      ++mismatches;
  }
  EXPECT_EQ(mismatches, 0u) << "of " << k << " samples";
  // the run moved the ship (a trajectory, not a ship at rest) and it rolled and heaved
  EXPECT_GT((run.back().p - run.front().p).head<2>().norm(), 0.8 * 6.4 * T);
  double z_lo = 1e9, z_hi = -1e9;
  for (const Sample& a : run) z_lo = std::min(z_lo, a.p.z()), z_hi = std::max(z_hi, a.p.z());
  EXPECT_GT(z_hi - z_lo, 0.05);
}

TEST(OneWorld, EveryCommandsWorldHasTheDatabaseElements) {
  const sim::Scenario s = config::load_scenario("default_drive");
  ASSERT_NE(s.vessels.front().database, nullptr);
  for (const auto& t : s.traffic) EXPECT_NE(t.database, nullptr) << t.name << " (its ghost's)";

  // seaway run, regress, snapshot: sim::run_scenario
  std::vector<std::string> run_names;
  sim::RunOptions ro;
  ro.duration_s = 0.05;
  ro.on_step = [&](const engine::World& w) {
    run_names = element_names(w, 0);
    return false;
  };
  ASSERT_TRUE(sim::run_scenario(s, ro).ok);
  EXPECT_TRUE(has(run_names, "radiation"));
  EXPECT_TRUE(has(run_names, "diffraction"));

  // seaway drive: the scenario's vessel and one spawned from its hull name
  DriveSim sim(s);
  const std::vector<std::string> drive_names = element_names(sim.world(), 0);
  EXPECT_EQ(drive_names, run_names);
  const std::size_t spawned = sim.spawn("ship120");
  EXPECT_EQ(element_names(sim.world(), int(spawned)), run_names);
  EXPECT_NE(sim.world().model().vessels.at(spawned)->database, nullptr);

  // seaway rao's towing tank, for the main job's hull
  const engine::VesselDesign wigley = config::load_vessel("wigley3");
  ASSERT_NE(wigley.database, nullptr) << "wigley3 names a strip-theory database";
  sim::TowingCase c;
  c.speed_m_s = 1.0;
  c.omega_rad_s = 4.0;
  const sim::TowingSetup setup = sim::towing_setup(wigley, c);
  const sim::ScenarioWorld tank(setup.scenario, setup.field);
  const std::vector<std::string> tank_names = element_names(tank.world(), 0);
  EXPECT_TRUE(has(tank_names, "radiation"));
  EXPECT_TRUE(has(tank_names, "diffraction"));
  EXPECT_TRUE(has(tank_names, "external")) << "the carriage";
  EXPECT_EQ(tank.world().model().vessels.at(0)->database, wigley.database);

  // a hull without a database stays without: the constant estimates
  const engine::VesselDesign barge = config::load_vessel("box_barge");
  EXPECT_EQ(barge.database, nullptr);
  // and reading without resolving leaves it to the caller
  EXPECT_EQ(config::load_vessel("wigley3", config::Hydrodynamics::kSpecOnly).database, nullptr);
}

// A database that cannot be read fails the scenario at load with one line naming the scenario,
// the vessel's hull and the database file, before anything runs.
TEST(OneWorld, ABadDatabaseFailsTheScenarioAtLoadNamingTheFiles) {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("seaway_bad_db_" + std::to_string(::getpid()));
  fs::create_directories(d);
  nlohmann::json hull = nlohmann::json::parse(
      std::ifstream(std::string(SEAWAY_SOURCE_DIR) + "/assets/hulls/hemisphere.json"));
  ASSERT_TRUE(hull.contains("hydrodynamics"));
  for (const char* k : {"mesh", "visual_mesh"})
    if (hull.contains(k) && hull[k].is_string())
      hull[k] = std::string(SEAWAY_SOURCE_DIR) + "/assets/hulls/" + hull[k].get<std::string>();
  hull["hydrodynamics"]["wamit"] = "broken.1";
  std::ofstream(d / "broken.1") << "not a WAMIT file\n1 2\n";
  std::ofstream(d / "hemi.json") << hull.dump();
  std::ofstream(d / "s.json") << R"({"world": {"duration_s": 1, "time_step_s": 0.01,
    "sea": {"type": "regular", "height_m": 0.5, "period_s": 6}},
    "vessels": [{"name": "h", "hull": {"file": "hemi.json"}}]})";
  std::string what;
  try {
    (void)config::load_scenario((d / "s.json").string());
  } catch (const Error& e) {
    what = e.what();
  }
  fs::remove_all(d);
  EXPECT_NE(what.find("s.json: vessels[0].hull: "), std::string::npos) << what;
  EXPECT_NE(what.find("broken.1"), std::string::npos) << what;
  EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
}

}  // namespace
}  // namespace seaway::apps
