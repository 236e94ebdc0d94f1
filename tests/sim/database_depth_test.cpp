// ctest-labels: unit
// A hydrodynamic database for another water depth than the scenario's sea is said, once, when
// the depth matters at the database's frequencies: the wave number at its lowest frequency
// against an independent solution of the dispersion relation ω² = g k tanh kh (bisection here;
// Dean & Dalrymple 1991, eq. 3.33).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "config/scenario_json.h"
#include "hydro/database.h"
#include "sim/scenario_world.h"

namespace seaway::sim {
namespace {

constexpr double kG = 9.81;

// k of ω² = g k tanh kh by bisection on k (h = ∞: ω²/g)
double k_bisect(double w, double h) {
  if (!std::isfinite(h)) return w * w / kG;
  double lo = 0.0, hi = 10.0 * (w * w / kG + w / std::sqrt(kG * h));
  for (int i = 0; i < 200; ++i) {
    const double k = 0.5 * (lo + hi);
    (kG * k * std::tanh(k * h) < w * w ? lo : hi) = k;
  }
  return 0.5 * (lo + hi);
}

hydro::Database database(double depth_m) {
  hydro::Database db;
  db.label = "test database";
  db.gravity_m_s2 = kG;
  db.depth_m = depth_m;
  db.omegas_rad_s = {0.3, 1.0, 2.0};
  db.excitation_omegas_rad_s = {0.25, 1.0, 2.0};  // the lower: 0.25 rad/s
  return db;
}

constexpr double kDeep = std::numeric_limits<double>::infinity();

TEST(DatabaseDepth, MismatchIsTheWaveNumbersDifferenceAtTheLowestFrequency) {
  for (double h : {5.0, 20.0, 60.0}) {
    SCOPED_TRACE(h);
    const double expect = k_bisect(0.25, h) / k_bisect(0.25, kDeep) - 1.0;
    EXPECT_NEAR(database_depth_mismatch(database(kDeep), h), expect, 1e-9 * expect);
    // the other way round: a finite-depth database in a deep sea
    EXPECT_NEAR(database_depth_mismatch(database(h), kDeep),
                std::abs(k_bisect(0.25, kDeep) / k_bisect(0.25, h) - 1.0), 1e-9);
  }
  // two finite depths
  EXPECT_NEAR(database_depth_mismatch(database(10.0), 30.0),
              std::abs(k_bisect(0.25, 30.0) / k_bisect(0.25, 10.0) - 1.0), 1e-9);
  // the same depth, and the spellings of deep water (∞, 0, negative)
  EXPECT_EQ(database_depth_mismatch(database(25.0), 25.0), 0.0);
  EXPECT_EQ(database_depth_mismatch(database(kDeep), 0.0), 0.0);
  EXPECT_EQ(database_depth_mismatch(database(-1.0), kDeep), 0.0);
}

TEST(DatabaseDepth, WarnsOnlyWhereTheDepthMattersAndSaysBothDepths) {
  // 20 m at 0.25 rad/s: kh = 0.36, k 2.86 times the deep-water k
  const std::string w = database_depth_warning(database(kDeep), 20.0, "ship");
  EXPECT_NE(w.find("vessel 'ship': its hydrodynamic database (test database) is for deep water "
                   "and the sea is 20 m deep"),
            std::string::npos)
      << w;
  const double pct = 100.0 * (k_bisect(0.25, 20.0) / k_bisect(0.25, kDeep) - 1.0);
  char expect[64];
  std::snprintf(expect, sizeof expect, "0.25 rad/s, the wave number differs by %.0f %%", pct);
  EXPECT_NE(w.find(expect), std::string::npos) << w << "\nexpected: " << expect;
  EXPECT_NE(database_depth_warning(database(8.0), kDeep, "b")
                .find("is for 8 m deep and the sea "
                      "is deep water"),
            std::string::npos);
  // 1000 m is deep for 0.25 rad/s (kh = 6.4: k within 1e-5 of deep water): no warning
  EXPECT_LT(database_depth_mismatch(database(kDeep), 1000.0), 1e-4);
  EXPECT_EQ(database_depth_warning(database(kDeep), 1000.0, "ship"), "");
  EXPECT_EQ(database_depth_warning(database(25.0), 25.0, "ship"), "");
}

TEST(DatabaseDepth, TheScenarioReaderSaysItOncePerVessel) {
  // the bundled hemisphere's WAMIT database is for deep water (its lowest frequency 0.1 rad/s
  // or so): in a 30 m sea the scenario loads and warns for that vessel only
  nlohmann::json j = nlohmann::json::parse(R"({
    "world": {"duration_s": 1, "depth_m": 30},
    "vessels": [{"name": "hemi", "hull": "hemisphere"},
                {"name": "box", "hull": "box_barge", "position_m": [100, 0]}]})");
  testing::internal::CaptureStderr();
  const Scenario s = config::read_scenario(j, "d.json", ".");
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_TRUE(s.vessels.at(0).database);
  const double d = database_depth_mismatch(*s.vessels[0].database, 30.0);
  EXPECT_GT(d, kDepthMismatch);
  EXPECT_NE(err.find("seaway: warning: d.json: vessel 'hemi': its hydrodynamic database ("),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("is for deep water and the sea is 30 m deep"), std::string::npos) << err;
  EXPECT_EQ(err.find("vessel 'box'"), std::string::npos) << err;
  EXPECT_EQ(err.find("seaway: warning: d.json: vessel"),
            err.rfind("seaway: warning: d.json: vessel"))
      << err;
  // deep water: nothing said
  j["world"].erase("depth_m");
  testing::internal::CaptureStderr();
  config::read_scenario(j, "d.json", ".");
  EXPECT_EQ(testing::internal::GetCapturedStderr().find("hydrodynamic database"),
            std::string::npos);
}

}  // namespace
}  // namespace seaway::sim
