// ctest-labels: unit physics
// Mirror symmetry of the 3D panel method (hydro/panel_method.h, "Symmetry"): the reduced
// systems (2 or 4 characters of the reflection group) must give the database of the full
// system, to 1e-10 relative (issue 25), on the hemisphere (quarter symmetry: x and y) and on the
// box barge (both planes, oblique headings so the diffraction right sides are not symmetric),
// with the irregular-frequency lid. A mesh that is not symmetric is used whole under "auto"
// and refused with one error line when a plane is asked for.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "buoyancy/hull_generators.h"
#include "buoyancy/mesh.h"
#include "config/hull_json.h"
#include "core/error.h"
#include "hydro/panel_method.h"
#include "tests/support/mirrored_mesh.h"

namespace {

using namespace seaway;
using namespace seaway::hydro;
constexpr double kPi = std::numbers::pi;

using seaway::testing::mirrored_mesh;

buoyancy::TriMesh hemisphere_W(int segments, int rings) {
  buoyancy::HemisphereParams p;
  p.radius_m = 5.0;
  p.deck_above_m = 1.0;
  p.segments = segments;
  p.rings = rings;
  buoyancy::TriMesh m = buoyancy::make_hemisphere(p);
  buoyancy::transform_mesh(m, 1.0, Eigen::Vector3d(0, 0, -5.0));  // flat face on z = 0
  return m;
}

// largest |a − b| over the largest |b|: the relative difference of two result sets
template <class M>
double rel(const std::vector<M>& a, const std::vector<M>& b) {
  double d = 0.0, s = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    d = std::max(d, (a[i] - b[i]).cwiseAbs().maxCoeff());
    s = std::max(s, b[i].cwiseAbs().maxCoeff());
  }
  return d / s;
}

void expect_same(const PanelResult& s, const PanelResult& f, double tol) {
  EXPECT_EQ(s.panels, f.panels);
  EXPECT_EQ(s.lid_panels, f.lid_panels);
  EXPECT_LT(rel(s.added_mass, f.added_mass), tol);
  EXPECT_LT(rel(s.damping, f.damping), tol);
  EXPECT_LT(rel(s.damping_far_field, f.damping_far_field), tol);
  EXPECT_LT(rel(std::vector<Matrix6d>{s.added_mass_inf}, {f.added_mass_inf}), tol);
  EXPECT_LT(rel(std::vector<Matrix6d>{s.added_mass_zero}, {f.added_mass_zero}), tol);
  for (std::size_t h = 0; h < f.froude_krylov.size(); ++h) {
    EXPECT_LT(rel(s.froude_krylov[h], f.froude_krylov[h]), tol) << "heading " << h;
    EXPECT_LT(rel(s.scattered[h], f.scattered[h]), tol) << "heading " << h;
    EXPECT_LT(rel(s.haskind[h], f.haskind[h]), tol) << "heading " << h;
  }
  EXPECT_NEAR(s.lid_potential_ratio, f.lid_potential_ratio, tol * f.lid_potential_ratio);
}

TEST(PanelMethodSymmetry, HemisphereQuarterSameAsFull) {
  const buoyancy::TriMesh mesh = mirrored_mesh(hemisphere_W(16, 5), true);
  PanelMethodOptions o;
  o.omegas_rad_s = {0.6, 2.3};  // ka 0.18 and 2.7 (above the first irregular frequency)
  o.headings_rad = {0.0, kPi / 6, kPi / 2};
  o.symmetry_reduce = false;  // the full system on the same panels (the mirrored lid)
  const PanelResult full = solve_panel_method(mesh, Eigen::Vector3d::Zero(), o, "t");
  o.symmetry_reduce = true;
  const PanelResult quarter = solve_panel_method(mesh, Eigen::Vector3d::Zero(), o, "t");
  EXPECT_EQ(full.symmetry, "");
  EXPECT_EQ(quarter.symmetry, "yx");
  EXPECT_GT(quarter.lid_panels, 0u);
  expect_same(quarter, full, 1e-10);
  // the quarter solve evaluates the wave part of about a quarter of the pairs
  EXPECT_LT(double(quarter.green_evaluations), 0.3 * double(full.green_evaluations));
}

TEST(PanelMethodSymmetry, BoxBargeDatabaseSameWithBothPlanes) {
  buoyancy::Hull barge = config::load_hull("box_barge");  // 30 × 10 × 4 m at 2 m draft
  buoyancy::BoxParams bp;
  bp.length_m = 30.0;
  bp.beam_m = 10.0;
  bp.depth_m = 4.0;
  bp.nx = 10;
  bp.ny = 4;
  bp.nz = 2;
  barge.mesh_H = mirrored_mesh(buoyancy::make_box(bp), true);
  PanelMethodOptions o;
  o.omegas_rad_s = {0.8, 2.37};  // the last at the (1,1) irregular frequency
  o.headings_rad = {0.0, kPi / 4, 2.0 * kPi / 3};
  o.symmetry = PanelSymmetry::kBoth;
  o.symmetry_reduce = false;
  const Database full = panel_method(barge, o);
  o.symmetry_reduce = true;
  const Database sym = panel_method(barge, o);
  const auto &f = full.speeds[0], &s = sym.speeds[0];
  EXPECT_LT(rel(s.added_mass, f.added_mass), 1e-10);
  EXPECT_LT(rel(s.damping, f.damping), 1e-10);
  EXPECT_LT(rel(std::vector<Matrix6d>{s.added_mass_inf}, {f.added_mass_inf}), 1e-10);
  EXPECT_LT(rel(std::vector<Matrix6d>{s.added_mass_zero}, {f.added_mass_zero}), 1e-10);
  for (std::size_t h = 0; h < f.froude_krylov.size(); ++h) {
    EXPECT_LT(rel(s.froude_krylov[h], f.froude_krylov[h]), 1e-10);
    EXPECT_LT(rel(s.scattered[h], f.scattered[h]), 1e-10);
  }
}

// The Wigley generator's mesh is port/starboard symmetric as it is (both sides split along the
// mirrored diagonal) but not fore/aft: "auto" finds y alone, and asking for both is refused.
TEST(PanelMethodSymmetry, WigleyPortStarboardFoundAndSame) {
  buoyancy::WigleyParams wp;
  wp.length_m = 40.0;
  wp.beam_m = 4.0;
  wp.draft_m = 2.5;
  wp.depth_m = 4.0;
  wp.stations = 16;
  wp.levels = 4;
  wp.levels_above = 1;
  buoyancy::TriMesh mesh = buoyancy::make_wigley(wp);
  buoyancy::transform_mesh(mesh, 1.0, Eigen::Vector3d(0, 0, -2.5));
  PanelMethodOptions o;
  o.omegas_rad_s = {0.9, 1.6};
  o.headings_rad = {kPi, 3.0 * kPi / 4.0};
  o.symmetry_reduce = false;
  const PanelResult full = solve_panel_method(mesh, Eigen::Vector3d(0, 0, -0.5), o, "t");
  o.symmetry_reduce = true;
  const PanelResult half = solve_panel_method(mesh, Eigen::Vector3d(0, 0, -0.5), o, "t");
  EXPECT_EQ(half.symmetry, "y");
  expect_same(half, full, 1e-10);
  o.symmetry = PanelSymmetry::kBoth;
  EXPECT_THROW(solve_panel_method(mesh, Eigen::Vector3d(0, 0, -0.5), o, "t"), Error);
}

TEST(PanelMethodSymmetry, AsymmetricMeshIsSolvedWholeOrRefused) {
  // the generator's hemisphere: every quad split along the same diagonal, so no triangle has
  // a mirror image
  const buoyancy::TriMesh mesh = hemisphere_W(12, 3);
  PanelMethodOptions o;
  o.omegas_rad_s = {1.0};
  o.zero_frequency = o.infinite_frequency = false;
  EXPECT_EQ(solve_panel_method(mesh, Eigen::Vector3d::Zero(), o, "t").symmetry, "");
  for (PanelSymmetry want :
       {PanelSymmetry::kPortStarboard, PanelSymmetry::kForeAft, PanelSymmetry::kBoth}) {
    o.symmetry = want;
    try {
      solve_panel_method(mesh, Eigen::Vector3d::Zero(), o, "hull.json");
      ADD_FAILURE() << "asymmetric mesh accepted";
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("hull.json: panel method: symmetry:"), std::string::npos) << m;
      EXPECT_NE(m.find("not symmetric"), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
}

}  // namespace
