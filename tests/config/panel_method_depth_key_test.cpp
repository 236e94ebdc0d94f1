// ctest-labels: unit
// The hull key "hydrodynamics": {"panel_method": {"depth_m": h}} (docs/hulls.md): parsed and
// validated with one line naming the file and the field, passed to the solver's options by the
// loader (with the mean drift, finite-depth since drift25), part of the cache key, and the
// database's depth written as WAMIT's HBOT in <stem>.pot by config::write_wamit (docs/formats.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "config/hull_json.h"
#include "config/hydrodb/cache.h"
#include "config/hydrodb/loader.h"
#include "config/hydrodb/wamit.h"
#include "core/error.h"
#include "hydro/panel_method.h"
#include "tests/support/scratch.h"

namespace {

using namespace seaway;

nlohmann::json hull_json(const std::string& panel_method) {
  return nlohmann::json::parse(R"({
    "name": "bowl",
    "geometry": {"generator": "hemisphere", "radius_m": 1.0, "deck_above_m": 0.2,
                 "segments": 8, "rings": 3, "rings_above": 1},
    "water_density_kg_m3": 1025.0, "float_at_draft_m": 1.0, "kg_m": 0.6,
    "gyradii_m": [0.5, 0.5, 0.5],
    "hydrodynamics": {"panel_method": )" +
                               panel_method + "}}");
}

TEST(PanelMethodDepthKey, ParsedIntoTheSettingsAndTheSolverOptions) {
  const buoyancy::Hull deep = config::read_hull(hull_json("{}"), "bowl.json", ".");
  EXPECT_EQ(deep.hydrodynamics.panel_method.depth_m, 0.0);
  const hydro::PanelMethodOptions od = config::panel_method_options(deep, 9.81);
  EXPECT_EQ(od.depth_m, 0.0);
  EXPECT_TRUE(od.mean_drift);
  const buoyancy::Hull h = config::read_hull(hull_json(R"({"depth_m": 3.5})"), "bowl.json", ".");
  EXPECT_EQ(h.hydrodynamics.panel_method.depth_m, 3.5);
  const hydro::PanelMethodOptions o = config::panel_method_options(h, 9.81);
  EXPECT_EQ(o.depth_m, 3.5);
  EXPECT_TRUE(o.mean_drift);  // in finite depth too since drift25 (hydro/mean_drift.h)
  // the cache tells the depths apart (and deep water keeps the key it had)
  EXPECT_NE(config::panel_method_cache_key(h, o), config::panel_method_cache_key(deep, od));
  hydro::PanelMethodOptions o0 = o;
  o0.depth_m = 0.0;
  o0.mean_drift = true;
  EXPECT_EQ(config::panel_method_cache_key(h, o0), config::panel_method_cache_key(deep, od));
}

TEST(PanelMethodDepthKey, ANonNumberIsOneLineNamingFileAndField) {
  try {
    config::read_hull(hull_json(R"({"depth_m": "deep"})"), "bowl.json", ".");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bowl.json"), std::string::npos) << m;
    EXPECT_NE(m.find("depth_m"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(PanelMethodDepthKey, TheHullBelowTheSeabedIsRefused) {
  // the bowl is 1 m deep: a 0.8 m seabed cuts it
  const buoyancy::Hull h = config::read_hull(hull_json(R"({"depth_m": 0.8})"), "bowl.json", ".");
  hydro::PanelMethodOptions o = config::panel_method_options(h, 9.81);
  o.omegas_rad_s = {2.0};
  o.headings_rad = {M_PI};
  try {
    hydro::panel_method(h, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("depth_m"), std::string::npos) << m;
    EXPECT_NE(m.find("below the seabed"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(PanelMethodDepthKey, TheDepthIsWrittenAsWamitHbot) {
  const buoyancy::Hull h = config::read_hull(hull_json(R"({"depth_m": 3.0})"), "bowl.json", ".");
  hydro::PanelMethodOptions o = config::panel_method_options(h, 9.81);
  o.omegas_rad_s = {1.5, 3.0};
  o.headings_rad = {M_PI};
  const hydro::Database db = hydro::panel_method(h, o);
  EXPECT_EQ(db.depth_m, 3.0);
  // A(0) in finite depth (drift25): computed, its heave entry listed as not existing (the
  // bowl's waterplane centroid is under G: roll and pitch exist), stated in a warning, and no A(0)
  // in the .1 (the .pot header says why)
  EXPECT_TRUE(db.speeds[0].has_added_mass_zero);
  ASSERT_EQ(db.speeds[0].added_mass_zero_undefined.size(), 1u);
  EXPECT_EQ(db.speeds[0].added_mass_zero_undefined[0][0], 2);
  EXPECT_EQ(db.speeds[0].added_mass_zero_undefined[0][1], 2);
  bool warned = false;
  for (const auto& w : db.warnings)
    warned = warned || w.find("A(0) in finite depth") != std::string::npos;
  EXPECT_TRUE(warned);
  // below the first frequency A is interpolated to A(0) where it exists and held where not
  {
    hydro::InterpolationOptions io;
    io.frequency_tail = true;
    const hydro::SpeedData& sd = db.speeds[0];
    const double w = 0.75, f = w / db.omegas_rad_s[0];
    const hydro::Radiation rr = hydro::radiation_at(db, w, 0.0, io);
    EXPECT_NEAR(rr.added_mass(2, 2), sd.added_mass[0](2, 2), 1e-12 * sd.added_mass[0](2, 2));
    EXPECT_NEAR(rr.added_mass(0, 0),
                (1 - f) * sd.added_mass_zero(0, 0) + f * sd.added_mass[0](0, 0),
                1e-12 * sd.added_mass[0](0, 0));
  }
  // the finite-depth mean drift is in the database (drift25), far and near field, free and fixed
  EXPECT_EQ(db.speeds[0].drift_far_field.size(), 1u);
  EXPECT_EQ(db.speeds[0].drift_near_field_fixed.size(), 1u);
  const auto dir = seaway::testing::scratch_dir("panel_depth_pot");
  for (double ulen : {1.0, 2.0}) {
    config::write_wamit(db, dir / "bowl", ulen);
    std::ifstream in(dir / "bowl.pot");
    std::string header;
    std::getline(in, header);
    EXPECT_NE(header.find("A(0) (PER = -1) not written"), std::string::npos) << header;
    {
      std::ifstream one(dir / "bowl.1");
      double per = 0.0;
      std::string rest;
      while (one >> per && std::getline(one, rest)) EXPECT_NE(per, -1.0);
    }
    double hbot = 0.0;
    in >> hbot;
    EXPECT_NEAR(hbot, 3.0 / ulen, 1e-9) << "ULEN " << ulen;
  }
  hydro::Database deep = db;
  deep.depth_m = std::numeric_limits<double>::infinity();
  config::write_wamit(deep, dir / "deep", 1.0);
  std::ifstream in(dir / "deep.pot");
  std::string header;
  std::getline(in, header);
  double hbot = 0.0;
  in >> hbot;
  EXPECT_EQ(hbot, -1.0);  // WAMIT's infinite depth
  // and read back: the depth from bowl.pot (ULEN 2 written last: HBOT 1.5 × 2), deep from deep.pot
  config::WamitOptions wo;
  wo.ulen_m = 2.0;
  EXPECT_NEAR(config::read_wamit(dir / "bowl.1", wo).depth_m, 3.0, 1e-9);
  EXPECT_TRUE(std::isinf(config::read_wamit(dir / "deep.1", {}).depth_m));
  // a malformed HBOT: one line naming the file, the line and the field
  {
    std::ofstream bad(dir / "deep.pot");
    bad << "header\nabc HBOT\n";
  }
  try {
    config::read_wamit(dir / "deep.1", {});
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("deep.pot: line 2: HBOT"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

}  // namespace
