// ctest-labels: unit
// The metrics table (sim/metrics.h): one list read by the scenario reader and the runner, so
// what a run reports is exactly what an `expect` may name, for every kind of vessel.
#include "sim/metrics.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "config/scenario_json.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "sim/runner.h"
#include "sim/scenario.h"

namespace seaway::sim {
namespace {

TEST(Metrics, NamesAreUniqueAndEveryOneHasAUnitAndADescription) {
  std::set<std::string> seen;
  for (const MetricDef& m : metric_table()) {
    EXPECT_TRUE(seen.insert(m.name).second) << m.name;
    EXPECT_FALSE(std::string(m.unit).empty()) << m.name;
    EXPECT_FALSE(std::string(m.description).empty()) << m.name;
    EXPECT_NE(m.compute, nullptr) << m.name;
  }
  EXPECT_GE(seen.size(), 50u);
}

// For each kind of vessel (each manoeuvre, a restrained vessel in a regular and an irregular
// sea), a short run reports exactly the names the reader accepts, in table order; and each of
// them is accepted in `expect` while a metric of another kind is refused with its reason.
TEST(Metrics, ARunReportsExactlyWhatTheReaderAccepts) {
  struct Case {
    const char* scenario;
    const char* foreign;  // a metric this vessel does not have
  };
  for (const Case& c : {Case{"ship120_turning_circle", "stop_time_s"},
                        Case{"ship120_zigzag_10_10", "tactical_diameter_m"},
                        Case{"ship120_stopping", "first_overshoot_deg"},
                        Case{"wigley3_head_seas_lambda_1p0L", "heave_std_ratio_linear"},
                        Case{"box_barge_jonswap_head_seas", "heave_rao_ratio_linear"}}) {
    SCOPED_TRACE(c.scenario);
    const Scenario s = config::load_scenario(c.scenario);
    RunOptions o;
    o.duration_s = 2.0;
    const RunResult r = run_scenario(s, o);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_FALSE(r.vessels.empty());
    const std::vector<std::string> accepted = scenario_metric_names(s.vessels[0], s.sea_components);
    std::vector<std::string> reported;
    for (const auto& m : r.vessels[0].metrics) reported.push_back(m.name);
    EXPECT_EQ(reported, accepted);
    // the reader takes every reported name in `expect` and refuses the foreign one
    nlohmann::json j = nlohmann::json::parse(read_file(s.file));
    for (const auto& n : reported) {
      j["expect"] = nlohmann::json::array(
          {{{"vessel", s.vessels[0].name}, {"metric", n}, {"value", 0}, {"tolerance", 1}}});
      EXPECT_NO_THROW(config::read_scenario(j, s.file, std::filesystem::path(s.file).parent_path()))
          << n;
    }
    j["expect"] = nlohmann::json::array(
        {{{"vessel", s.vessels[0].name}, {"metric", c.foreign}, {"value", 0}, {"tolerance", 1}}});
    try {
      config::read_scenario(j, s.file, std::filesystem::path(s.file).parent_path());
      ADD_FAILURE() << c.foreign << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(c.foreign), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace seaway::sim
