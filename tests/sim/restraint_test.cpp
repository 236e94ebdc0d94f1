// ctest-labels: unit physics
// The soft surge/sway/yaw restraint (sim/restraint.h) and its scenario form: stiffness and
// damping from the hull's inertia and the period; the wrench in the carriage's axes at any
// heading; a restrained hull towed in calm water stays with its carriage; the scenario keys
// `restraint` and `world.transient_s`, and the linear-model metrics' requirements, rejected
// with one line naming the file and key path.
#include "sim/restraint.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "config/hull_json.h"
#include "config/scenario_json.h"
#include "core/error.h"
#include "sim/runner.h"
#include "sim/scenario.h"

namespace seaway::sim {
namespace {

TEST(Restraint, StiffnessAndDampingFromInertiaAndPeriod) {
  const buoyancy::Hull h = config::load_hull("wigley3");
  const Restraint r = soft_restraint(h, 15.0, 0.7);
  const Eigen::Matrix<double, 6, 6> M = h.mass_matrix() + h.added_mass;
  const double wn = 2 * M_PI / 15.0;
  for (int i : {0, 1, 5}) {
    EXPECT_NEAR(r.stiffness(i), M(i, i) * wn * wn, 1e-12 * r.stiffness(i));
    EXPECT_NEAR(r.damping(i), 2 * 0.7 * M(i, i) * wn, 1e-12 * r.damping(i));
  }
  for (int i : {2, 3, 4}) {
    EXPECT_EQ(r.stiffness(i), 0.0);
    EXPECT_EQ(r.damping(i), 0.0);
  }
  EXPECT_THROW(soft_restraint(h, 0.0, 0.7), Error);
  EXPECT_THROW(soft_restraint(h, 10.0, -1.0), Error);
}

TEST(Restraint, WrenchActsInTheCarriagesAxes) {
  Restraint r;
  r.stiffness << 10, 20, 0, 0, 0, 30;
  r.damping << 1, 2, 0, 0, 0, 3;
  Carriage c;
  c.p0_W = Eigen::Vector3d(5, 7, -1);
  c.yaw_rad = M_PI / 2;  // heading north: carriage x = world y, carriage y (port) = world −x
  c.speed_m_s = 2.0;
  c.tow_force_N = 100.0;
  const engine::ExternalWrench f = restraint_wrench(r, c);
  Pose p;
  p.R_WB = Eigen::AngleAxisd(M_PI / 2 + 0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // at t = 3 s the carriage is at (5, 13); G is 0.5 m ahead of it and 0.2 m to port
  p.p_WB = Eigen::Vector3d(5 - 0.2, 13 + 0.5, -1);
  Twist tw;
  tw.v_WB = Eigen::Vector3d(-0.3, 2.0 + 0.4, 0);  // surge 0.4 faster than U, sway 0.3 to port
  tw.w_WB = Eigen::Vector3d(0, 0, 0.05);
  const Wrench w = f(3.0, p, tw);
  const double fx_c = 100.0 - 10 * 0.5 - 1 * 0.4, fy_c = -20 * 0.2 - 2 * 0.3;
  EXPECT_NEAR(w.force_W.y(), fx_c, 1e-9);   // carriage x = world y
  EXPECT_NEAR(w.force_W.x(), -fy_c, 1e-9);  // carriage y = world −x
  EXPECT_NEAR(w.force_W.z(), 0.0, 1e-12);
  EXPECT_NEAR(w.torque_W.z(), -30 * 0.1 - 3 * 0.05, 1e-9);
}

nlohmann::json towed(double duration) {
  return nlohmann::json::parse(R"({
    "world": {"duration_s": 0, "time_step_s": 0.005,
              "sea": {"type": "list", "density_kg_m3": 1000, "waves": [{"amplitude_m": 0, "period_s": 10}]}},
    "vessels": [{"name": "w", "hull": "wigley3", "heading_deg": 30, "speed_m_s": 1.085,
                 "position_m": [3, -2], "restraint": {"period_s": 15}}],
    "outputs": {"recording": "", "summary": ""}})")
      .patch(nlohmann::json::parse(R"([{"op": "replace", "path": "/world/duration_s", "value": )" +
                                   std::to_string(duration) + "}]"));
}

TEST(Restraint, ATowedHullStaysWithItsCarriage) {
  // calm water, towed at Fn 0.2 heading 030°: the feed-forward tow force balances the
  // resistance, so after 20 s G is where the carriage is and moves at U along the heading
  const Scenario s = config::read_scenario(towed(20.0), "t.json", ".");
  ASSERT_TRUE(s.vessels[0].restraint.enabled);
  EXPECT_DOUBLE_EQ(s.vessels[0].restraint.damping_ratio, 0.7);
  const RunResult r = run_scenario(s);
  ASSERT_TRUE(r.ok) << r.error;
  const VesselResult& v = r.vessels[0];
  const double d = 1.085 * 20.0, psi = 30 * M_PI / 180;
  EXPECT_NEAR(v.metric("final_x_m"), 3 + d * std::sin(psi), 0.02);
  EXPECT_NEAR(v.metric("final_y_m"), -2 + d * std::cos(psi), 0.02);
  EXPECT_NEAR(v.metric("final_speed_m_s"), 1.085, 0.005);
  EXPECT_NEAR(v.metric("final_heading_deg"), 30.0, 0.05);
  // in a calm "sea" of one zero-amplitude wave the RAO ratios exist but are NaN (0/0)
  EXPECT_TRUE(std::isnan(v.metric("heave_rao_ratio_linear")));
}

std::string error_of(const nlohmann::json& j) {
  try {
    config::read_scenario(j, "s.json", ".");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Restraint, ScenarioKeysAndMetricRequirementsAreChecked) {
  const nlohmann::json ok = towed(10.0);
  auto with = [&](auto edit) {
    nlohmann::json j = ok;
    edit(j);
    return error_of(j);
  };
  EXPECT_EQ(with([](auto&) {}), "(no error)");
  EXPECT_EQ(with([](auto& j) { j["vessels"][0]["restraint"]["period"] = 1; }),
            "s.json: vessels[0].restraint.period: unknown key");
  EXPECT_NE(with([](auto& j) {
              j["vessels"][0]["restraint"]["period_s"] = -1;
            }).find("s.json: vessels[0].restraint.period_s: must lie in (0, 3600]"),
            std::string::npos);
  EXPECT_NE(with([](auto& j) {
              j["vessels"][0]["restraint"].erase("period_s");
            }).find("s.json: vessels[0].restraint.period_s: missing"),
            std::string::npos);
  EXPECT_NE(with([](auto& j) {
              j["world"]["transient_s"] = 10;
            }).find("s.json: world.transient_s: must lie in [0, duration_s)"),
            std::string::npos);
  // an RAO ratio needs a restraint …
  EXPECT_NE(
      with([](auto& j) {
        j["vessels"][0].erase("restraint");
        j["expect"] = {{{"metric", "heave_rao_ratio_linear"}, {"value", 1}, {"tolerance", 0.1}}};
      })
          .find("s.json: expect[0].metric: heave_rao_ratio_linear compares with the linear "
                "model about steady motion: the vessel needs a `restraint`"),
      std::string::npos);
  // … and a regular sea; a band ratio an irregular one
  EXPECT_NE(
      with([](auto& j) {
        j["world"]["sea"] = {{"type", "jonswap"}, {"hs_m", 1}, {"tp_s", 8}};
        j["expect"] = {{{"metric", "pitch_rao_ratio_linear"}, {"value", 1}, {"tolerance", 0.1}}};
      })
          .find("s.json: expect[0].metric: pitch_rao_ratio_linear needs a regular sea "
                "(exactly one wave component), the sea has 64"),
      std::string::npos);
  EXPECT_NE(
      with([](auto& j) {
        j["expect"] = {{{"metric", "heave_band2_ratio_linear"}, {"value", 1}, {"tolerance", 0.1}}};
      }).find("needs an irregular sea (two or more wave components), the sea has 1"),
      std::string::npos);
  EXPECT_EQ(with([](auto& j) {
              j["world"]["sea"] = {{"type", "jonswap"}, {"hs_m", 1}, {"tp_s", 8}};
              j["expect"] = {
                  {{"metric", "heave_band2_ratio_linear"}, {"value", 1}, {"tolerance", 0.1}},
                  {{"metric", "roll_std_ratio_linear"}, {"value", 1}, {"tolerance", 0.1}}};
            }),
            "(no error)");
}

TEST(Restraint, CatalogueManoeuvresAreBundledNames) {
  // the IMO manoeuvres live in the regression catalogue and still load by name (seaway run)
  for (const char* n : {"ship120_turning_circle", "ship120_zigzag_10_10", "ship120_stopping"}) {
    const Scenario s = config::load_scenario(n);
    EXPECT_NE(s.file.find("scenarios/regress/"), std::string::npos) << n;
  }
  EXPECT_EQ(config::load_scenario("box_barge_waves").file.find("regress"), std::string::npos);
}

}  // namespace
}  // namespace seaway::sim
