// ctest-labels: unit
// `"hydrodynamics": {"strip_theory": {...}}` in a hull file: each bad value is one error line
// naming the file and the field; the defaults cover the RAO range λ/L 0.3–5 (deep water
// ω = √(2πg/λ)) and the head-sea encounter frequencies ω_e = ω + ω²U/g at the highest speed;
// the loader builds a strip-theory database.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "config/hull_json.h"
#include "config/hydrodb/loader.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "tests/support/scratch.h"

namespace seaway::config {
namespace {

std::filesystem::path write_hull(const std::filesystem::path& dir, const nlohmann::json& st) {
  nlohmann::json j =
      nlohmann::json::parse(read_file(buoyancy::asset_dir() / "hulls" / "wigley3.json"));
  j["hydrodynamics"] = {{"strip_theory", st}};
  const auto p = dir / "h.json";
  write_file_atomic(p, j.dump());
  return p;
}

std::string load_error(const nlohmann::json& st) {
  const auto dir = seaway::testing::scratch_dir("strip_loader_bad");
  const auto p = write_hull(dir, st);
  try {
    config::load_hull(p.string());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(StripLoader, EachBadValueIsOneLineNamingFileAndField) {
  const std::vector<std::pair<nlohmann::json, std::string>> cases = {
      {{{"stations", 2}}, "stations"},
      {{{"stations", "many"}}, "stations"},
      {{{"panels", 1000}}, "panels"},
      {{{"frequencies", 1}}, "frequencies"},
      {{{"froude_numbers", {0.0, 1.5}}}, "froude_numbers"},
      {{{"froude_numbers", {0.2, 0.1}}}, "froude_numbers"},
      {{{"froude_numbers", nlohmann::json::array()}}, "froude_numbers"},
      {{{"froude_numbers", {0.1}}, {"speeds_m_s", {1.0}}}, "speeds_m_s"},
      {{{"speeds_m_s", {-1.0}}}, "speeds_m_s"},
      {{{"headings_deg", {0.0, 270.0}}}, "headings_deg"},
      {{{"omega_range_rad_s", {3.0}}}, "omega_range_rad_s"},
      {{{"omega_range_rad_s", {3.0, 1.0}}}, "omega_range_rad_s"},
      {{{"roll_amplitude_deg", 0.0}}, "roll_amplitude_deg"},
      {{{"viscous_roll_damping", 3}}, "viscous_roll_damping"},
      {{{"statoins", 40}}, "statoins"},
  };
  for (const auto& [st, field] : cases) {
    const std::string e = load_error(st);
    SCOPED_TRACE(st.dump());
    EXPECT_NE(e.find("h.json"), std::string::npos) << e;
    EXPECT_NE(e.find(field), std::string::npos) << e;
    EXPECT_NE(e.find("strip_theory"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(StripLoader, DefaultsCoverTheRaoRangeAndTheEncounterFrequencies) {
  for (const char* name : {"wigley3", "ship120"}) {
    SCOPED_TRACE(name);
    const buoyancy::Hull h = config::load_hull(name);
    const double g = 9.81, L = h.extent_m().x();
    const hydro::StripTheoryOptions o = strip_theory_options(h, g);
    EXPECT_EQ(o.stations, 40);
    EXPECT_EQ(o.omegas_rad_s.size(), 40u);
    ASSERT_EQ(o.wave_omegas_rad_s.size(), 40u);
    EXPECT_EQ(o.headings_rad.size(), 13u);
    auto w_of = [&](double lol) { return std::sqrt(2 * M_PI * g / (lol * L)); };
    EXPECT_LE(o.wave_omegas_rad_s.front(), w_of(5.0));
    EXPECT_GE(o.wave_omegas_rad_s.back(), w_of(0.3));
    const double u = 0.3 * std::sqrt(g * L);  // the highest default Fn
    const double w = w_of(0.3);
    EXPECT_GE(o.omegas_rad_s.back(), w + w * w * u / g);
    EXPECT_LE(o.omegas_rad_s.front(), w_of(5.0));
    for (std::size_t i = 1; i < o.omegas_rad_s.size(); ++i)
      EXPECT_GT(o.omegas_rad_s[i], o.omegas_rad_s[i - 1]);
  }
}

TEST(StripLoader, SettingsReachTheOptions) {
  const auto dir = seaway::testing::scratch_dir("strip_loader_opts");
  const auto p = write_hull(dir, {{"stations", 12},
                                  {"panels", 10},
                                  {"frequencies", 8},
                                  {"speeds_m_s", {0.0, 1.0}},
                                  {"headings_deg", {90, 180}},
                                  {"omega_range_rad_s", {2.0, 9.0}}});
  const buoyancy::Hull h = config::load_hull(p.string());
  const hydro::StripTheoryOptions o = strip_theory_options(h, 9.81);
  EXPECT_EQ(o.stations, 12);
  EXPECT_EQ(o.panels, 10);
  EXPECT_EQ(o.speeds_m_s, (std::vector<double>{0.0, 1.0}));
  ASSERT_EQ(o.headings_rad.size(), 2u);
  EXPECT_NEAR(o.headings_rad[1], M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(o.wave_omegas_rad_s.front(), 2.0);
  EXPECT_DOUBLE_EQ(o.wave_omegas_rad_s.back(), 9.0);
  // and the loader builds the database from them (no cache: an empty directory)
  std::vector<std::string> notes;
  const auto db = load_hydrodynamics(h, {}, [&](const std::string& n) { notes.push_back(n); });
  ASSERT_TRUE(db.has_value());
  EXPECT_EQ(db->method, hydro::Method::kStripTheory);
  EXPECT_EQ(db->speeds.size(), 2u);
  EXPECT_EQ(db->omegas_rad_s.size(), 8u);
  EXPECT_TRUE(notes.empty());
}

}  // namespace
}  // namespace seaway::config
