// ctest-labels: unit
// Hull JSON: every bundled hull loads and floats at equilibrium with positive GM; bad hull
// files give one line naming the file, the key and the problem.
#include "buoyancy/hull.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "buoyancy/hydrostatics.h"
#include "config/hull_json.h"
#include "core/error.h"

namespace seaway::buoyancy {
namespace {

namespace fs = std::filesystem;

std::string load_error(const std::string& text, const std::string& name = "bad.json") {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_hull_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  try {
    config::load_hull(p.string());
  } catch (const Error& e) {
    std::string msg = e.what();
    const std::string prefix = p.string() + ": ";
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return msg.substr(prefix.size());
  }
  return "(no error)";
}

TEST(Hull, BundledHullsLoadAndFloat) {
  const auto names = bundled_hulls();
  for (const char* want : {"wigley1", "wigley3", "box_barge", "hemisphere", "ship120"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  for (const auto& n : names) {
    const Hull h = config::load_hull(n);
    EXPECT_TRUE(h.warnings.empty()) << n;
    EXPECT_GT(h.mass_kg, 0) << n;
    const Equilibrium e =
        solve_equilibrium(h.mesh_H, h.mass_kg, h.cg_H, h.water_density_kg_m3, 9.81);
    EXPECT_NEAR(e.hydrostatics.displacement_kg / h.mass_kg, 1.0, 1e-8) << n;
    EXPECT_GT(e.hydrostatics.gm_t_m, 0.0) << n;
    EXPECT_NEAR(e.hydrostatics.attitude.heel_rad, 0.0, 1e-6) << n;
    EXPECT_NEAR(e.hydrostatics.attitude.trim_rad, 0.0, 1e-6) << n;
    if (h.design_draft_m) {
      EXPECT_NEAR(e.hydrostatics.attitude.draft_m, *h.design_draft_m, 1e-6) << n;
    }
  }
}

TEST(Hull, Wigley3MassMatchesReportVolume) {
  // wigley_hulls.csv: model III displaces 0.078 m³ of fresh water
  const Hull h = config::load_hull("wigley3");
  EXPECT_NEAR(h.mass_kg / (1000 * 0.078), 1.0, 0.005);
}

TEST(Hull, BoxBargeFromFileMatchesAnalyticHydrostatics) {
  const Hull h = config::load_hull("box_barge");
  const Hydrostatics s = compute_hydrostatics(h.mesh_H, {2.0, 0, 0}, 1025, 9.81, h.mass_kg, h.cg_H);
  EXPECT_NEAR(s.volume_m3, 30 * 10 * 2, 1e-9);
  EXPECT_NEAR(s.gm_t_m, 1 + 100.0 / 24 - 2.5, 1e-9);
}

TEST(Hull, ShipHasVisualMesh) {
  // (its propeller and rudder: tests/config/vessel_json_test.cpp)
  const Hull h = config::load_hull("ship120");
  EXPECT_TRUE(fs::exists(h.visual_mesh_file));
  const auto ext = h.extent_m();
  EXPECT_NEAR(ext.x(), 120, 1e-6);
  // strip theory gives its radiation; the file adds only the surge added mass it lacks and
  // keeps the manoeuvring derivatives (sway–yaw only)
  EXPECT_EQ(h.hydrodynamics.kind, HydrodynamicsSpec::Kind::kStripTheory);
  EXPECT_GT(h.added_mass(0, 0), 0);
  EXPECT_EQ(h.added_mass(2, 2), 0);
  EXPECT_GT(h.manoeuvring_damping(1, 1), 0);
  EXPECT_GT(h.manoeuvring_damping(5, 5), 0);
  EXPECT_TRUE(h.linear_damping.isZero());
}

TEST(Hull, BadFilesGiveOneClearLine) {
  const std::string box = R"("geometry": {"generator": "box"})";
  EXPECT_EQ(load_error("{" + box + R"(, "mass_kg": 100, "colour": 1})"), "colour: unknown key");
  EXPECT_EQ(load_error("{" + box + R"(, "mass_kg": -3})"),
            "mass_kg: must be positive, got -3.000000");
  EXPECT_EQ(load_error("{" + box + R"(})"),
            "mass_kg: give exactly one of 'mass_kg' and 'float_at_draft_m'");
  EXPECT_EQ(load_error(R"({"geometry": {"generator": "box", "beam": 2}, "mass_kg": 1})"),
            "geometry: beam: unknown key");
  EXPECT_EQ(
      load_error(R"({"geometry": {"generator": "boat"}, "mass_kg": 1})"),
      "geometry: generator: unknown generator 'boat' (wigley, box, cylinder, sphere, hemisphere)");
  EXPECT_EQ(load_error(R"({"geometry": {"generator": "box", "length_m": -2}, "mass_kg": 1})"),
            "geometry: length_m: must be positive, got -2.000000");
  EXPECT_EQ(load_error("{" + box + R"(, "mass_kg": 1e9})").substr(0, 40),
            "mass_kg: exceeds the displacement of the");
  EXPECT_EQ(load_error("{" + box + R"(, "mass_kg": 10, "gyradii_m": [1, 2]})"),
            "gyradii_m: expected an array of 3 numbers");
  EXPECT_EQ(load_error("{" + box + R"(, "mass_kg": 10, "added_mass": [1, 2, 3, 4, 5, -6]})"),
            "added_mass: diagonal term 6 must be >= 0");
  EXPECT_EQ(load_error(R"({"geometry": {"mesh": "nothere.obj"}, "mass_kg": 1})").substr(0, 34),
            "geometry: mesh: no such file /tmp/");
  EXPECT_NE(load_error(R"({"geometry": {"generator": "box"}, "mass_kg": 1)").find("invalid JSON"),
            std::string::npos);
  EXPECT_NE(load_error(R"({"geometry": {"generator": "box", "length_m": 1e999}, "mass_kg": 1})")
                .find("invalid JSON: "),
            std::string::npos);
  EXPECT_EQ(load_error("{" + box + R"(, "float_at_draft_m": 9})"),
            "float_at_draft_m: must lie between the keel and the deck (0.000000 to 3.000000 m)");
  EXPECT_EQ(load_error("{" + box + R"(, "mass_kg": 10, "actuators": [{"type": "sail"}]})"),
            "actuators[0]: type: unknown actuator type 'sail' (propeller, rudder)");
  // a directory where a file is named: said so, not "no such file"
  const std::string mesh_dir = load_error(R"({"geometry": {"mesh": "."}, "mass_kg": 1})");
  EXPECT_EQ(mesh_dir.rfind("geometry: mesh: ", 0), 0u) << mesh_dir;
  EXPECT_NE(mesh_dir.find(" is a directory, not a file"), std::string::npos) << mesh_dir;
  const std::string db_dir =
      load_error("{" + box + R"(, "mass_kg": 10, "hydrodynamics": {"capytaine": "."}})");
  EXPECT_EQ(db_dir.rfind("hydrodynamics: capytaine: ", 0), 0u) << db_dir;
  EXPECT_NE(db_dir.find(" is a directory, not a file"), std::string::npos) << db_dir;
}

TEST(Hull, OpenMeshFileIsRejectedNamingTheHull) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_hull_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "open.obj")
      << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\n";
  EXPECT_EQ(load_error(R"({"geometry": {"mesh": "open.obj"}, "mass_kg": 0.01})").substr(0, 40),
            "geometry: mesh is not closed: 3 edge(s) ");
  std::ofstream(dir / "garbage.stl") << "\x01\x02 garbage \xff\xfe";
  EXPECT_EQ(load_error(R"({"geometry": {"mesh": "garbage.stl"}, "mass_kg": 0.01})").substr(0, 16),
            "geometry: mesh: ");
}

// mass_kg without a centre of gravity: G goes under B at the level draft, KG defaults to the
// height of the mesh's volume centroid (1.5 m for a 3 m deep box)
TEST(Hull, MassWithoutCgFloatsLevel) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_hull_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "m.json") << R"({"geometry": {"generator": "box", "length_m": 10,
      "beam_m": 4, "depth_m": 3}, "mass_kg": 61500, "water_density_kg_m3": 1025})";
  const Hull h = config::load_hull((dir / "m.json").string());
  EXPECT_NEAR(h.cg_H.z(), 1.5, 1e-12);
  EXPECT_NEAR(h.cg_H.x(), 0.0, 1e-9);
  EXPECT_NEAR(h.cg_H.y(), 0.0, 1e-9);
  const Equilibrium e = solve_equilibrium(h.mesh_H, h.mass_kg, h.cg_H, 1025, 9.81);
  EXPECT_NEAR(e.hydrostatics.attitude.draft_m, 61500.0 / (1025 * 40), 1e-9);  // ∇ = L B T
  EXPECT_NEAR(e.hydrostatics.attitude.trim_rad, 0.0, 1e-9);
}

TEST(Hull, UnknownBundledNameListsTheBundledOnes) {
  try {
    config::load_hull("titanic");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("wigley3"), std::string::npos) << e.what();
  }
}

TEST(Hull, MassMatrixAndBodyFrame) {
  const Hull h = config::load_hull("box_barge");
  const auto M = h.mass_matrix();
  EXPECT_DOUBLE_EQ(M(0, 0), h.mass_kg);
  EXPECT_DOUBLE_EQ(M(3, 3), h.mass_kg * 3.5 * 3.5);
  const TriMesh b = h.mesh_B();
  EXPECT_NEAR(volume_props(b).centroid_m.z(), 2.0 - 2.5, 1e-9);  // box centroid 2 m above keel
}

}  // namespace
}  // namespace seaway::buoyancy
