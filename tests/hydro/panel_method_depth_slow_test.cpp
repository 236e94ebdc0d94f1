// ctest-labels: slow physics
// The panel method in finite depth (hydro/panel_method.h, depth_m): a bottom-mounted
// surface-piercing vertical cylinder, fixed, with no bottom panels (the seabed is in the Green
// function, hydro/green_function_depth.h), against the exact horizontal excitation of MacCamy &
// Fuchs (1954), "Wave forces on piles: a diffraction theory", US Army Corps of Engineers, Beach
// Erosion Board, Tech. Memo 69. For the incident potential φ_I = (igA/ω) cosh k(z+h)/cosh kh
// e^{−ikx} the scattered field of a cylinder r = a is the series in Hₙ⁽²⁾(kr)/Hₙ⁽²⁾'(ka)
// (e^{iωt}), and the pressure integrated over the cylinder leaves the n = 1 term only:
//   |F_x| = ρ g A (4/k²) tanh(kh) / |H₁'(ka)|,  H₁' = J₁' − i Y₁', J₁' = J₀ − J₁/x, Y₁' = Y₀ − Y₁/x
// (the depth integral ∫_{−h}^0 cosh k(z+h) dz / cosh kh = tanh(kh)/k; in deep water tanh → 1);
// the Bessel functions from std::cyl_bessel_j / std::cyl_neumann.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "buoyancy/hull_generators.h"
#include "buoyancy/mesh.h"
#include "config/hull_json.h"
#include "hydro/mean_drift.h"
#include "hydro/panel_method.h"
#include "tests/support/cylinder_drift.h"
#include "tests/support/mirrored_mesh.h"

namespace {

using namespace seaway;
using namespace seaway::hydro;
constexpr double kRho = 1025.0, kG = 9.81;

// an exactly mirror-symmetric copy of m (the x > 0, y > 0 quarter mirrored twice)
buoyancy::TriMesh quarter_mirrored(const buoyancy::TriMesh& m) {
  return seaway::testing::mirrored_mesh(m, true);
}

// a vertical cylinder of radius a standing on the seabed z = −h, its side only (levels up to
// the seabed, two more above the waterline), the bottom cap dropped
// (grading > 1: the levels z_j = −h (j/levels)^grading, finer towards the waterline, where the
// drift's integrands are largest)
buoyancy::TriMesh standing_cylinder(double a, double h, int segments, int levels,
                                    double grading = 1.0) {
  buoyancy::CylinderParams p;
  p.radius_m = a;
  p.height_m = h + 2.0 * h / levels;
  p.segments = segments;
  p.levels = levels + 2;
  p.rings = 2;
  buoyancy::TriMesh m = buoyancy::make_cylinder(p);
  buoyancy::transform_mesh(m, 1.0, Eigen::Vector3d(0, 0, -h));
  for (auto& v : m.vertices)
    if (v.z() < 0.0 && v.z() > -h) v.z() = -h * std::pow(-v.z() / h, grading);
  buoyancy::TriMesh side;
  side.vertices = m.vertices;
  for (const auto& t : m.triangles) {
    double zmax = -1e300;
    for (auto k : t) zmax = std::max(zmax, m.vertices[k].z());
    if (zmax > -h + 1e-9) side.triangles.push_back(t);  // not on the seabed
  }
  return quarter_mirrored(side);
}

// MacCamy & Fuchs (1954): the horizontal excitation per unit wave amplitude [N/m]
double maccamy_fuchs(double k, double a, double h) {
  const double x = k * a;
  const double j0 = std::cyl_bessel_j(0.0, x), j1 = std::cyl_bessel_j(1.0, x);
  const double y0 = std::cyl_neumann(0.0, x), y1 = std::cyl_neumann(1.0, x);
  const double dj = j0 - j1 / x, dy = y0 - y1 / x;
  return kRho * kG * 4.0 / (k * k) * std::tanh(k * h) / std::hypot(dj, dy);
}

TEST(PanelMethodFiniteDepthCylinder, StandingSurgeExcitationMatchesMacCamyFuchs) {
  const double a = 1.0, h = 2.0;
  PanelMethodOptions o;
  o.depth_m = h;
  o.zero_frequency = o.infinite_frequency = false;
  o.headings_rad = {0.0};
  const std::vector<double> kas{0.5, 1.0, 2.0};
  for (double ka : kas) {
    const double k = ka / a;
    o.omegas_rad_s.push_back(std::sqrt(kG * k * std::tanh(k * h)));
  }
  const buoyancy::TriMesh mesh = standing_cylinder(a, h, 32, 8);
  const PanelResult r = solve_panel_method(mesh, Eigen::Vector3d::Zero(), o, "cylinder");
  std::printf("standing cylinder h/a = 2: %zu panels, lid %zu, symmetry %s, %.2f s\n", r.panels,
              r.lid_panels, r.symmetry.c_str(), r.assembly_s + r.solve_s + r.post_s);
  for (std::size_t i = 0; i < kas.size(); ++i) {
    const double ref = maccamy_fuchs(kas[i] / a, a, h);
    const double X = std::abs(r.froude_krylov[0][i][0] + r.scattered[0][i][0]);
    const double Xh = std::abs(r.haskind[0][i][0]);
    std::printf("  ka %.1f: MacCamy-Fuchs %.1f, panel method %.1f (%+.2f%%), Haskind %+.2f%%\n",
                kas[i], ref, X, 100 * (X / ref - 1), 100 * (Xh / ref - 1));
    EXPECT_NEAR(X, ref, 0.02 * ref) << "ka " << kas[i];
    EXPECT_NEAR(Xh, ref, 0.02 * ref) << "ka " << kas[i];
  }
}

// The mean drift in finite depth (hydro/mean_drift.h, docs/physics.md "Mean drift in finite
// depth") on the standing cylinder, fixed, against the analytic drift of the MacCamy–Fuchs
// finite-depth series (tests/support/cylinder_drift.h), whose near-field (pressure) and
// far-field (momentum flux × γ) evaluations are checked against each other first; kh = 1 and 0.5
// at ka = 1, head-on waves β = 0 and β = 60°.
TEST(PanelMethodFiniteDepthCylinder, StandingCylinderMeanDriftMatchesMacCamyFuchs) {
  const double a = 1.0;
  // the two analytic evaluations agree (the γ of the far field is the depth integral of the
  // momentum flux): measured to 1e-13; and deep enough they are the deep-water drift
  for (double kh : {0.3, 0.5, 1.0, 2.0}) {
    const double n = seaway::testing::standing_cylinder_drift_near(1.0, a, kh);
    const double f = seaway::testing::standing_cylinder_drift_far(1.0, a, kh);
    EXPECT_NEAR(n, f, 1e-9 * f) << "kh " << kh;
  }
  EXPECT_NEAR(seaway::testing::standing_cylinder_drift_near(1.0, a, 20.0),
              seaway::testing::cylinder_drift_analytic(1.0, a), 1e-9 * 1e4);
  for (double h : {1.0, 0.5}) {
    PanelMethodOptions o;
    o.depth_m = h;
    o.zero_frequency = o.infinite_frequency = false;
    o.keep_potentials = true;
    o.headings_rad = {0.0, std::numbers::pi / 3};
    const double k = 1.0 / a;
    o.omegas_rad_s = {std::sqrt(kG * k * std::tanh(k * h))};
    const PanelResult r =
        solve_panel_method(standing_cylinder(a, h, 32, 8, 2.0), Eigen::Vector3d::Zero(), o, "cyl");
    const MeanDrift md = mean_drift(drift_input(r, o), MeanDriftOptions{}, "cyl");
    const double ref = seaway::testing::standing_cylinder_drift_near(1.0, a, h);
    for (std::size_t hh = 0; hh < o.headings_rad.size(); ++hh) {
      const double b = o.headings_rad[hh];
      const Vector6d& F = md.fixed.far_field[hh][0];
      const Vector6d& N = md.fixed.near_field[hh][0];
      const double Ff = F[0] * std::cos(b) + F[1] * std::sin(b);
      const double Fn = N[0] * std::cos(b) + N[1] * std::sin(b);
      std::printf(
          "standing cylinder ka 1, kh %.2f, beta %.0f deg (%zu panels, %.1f s): analytic %.2f, far "
          "%.2f (%+.2f%%), near %.2f (%+.2f%%), optical residual %.2e, deep-water analytic %.2f\n",
          k * h, b * 180 / std::numbers::pi, r.panels, r.assembly_s + r.solve_s + r.post_s, ref, Ff,
          100 * (Ff / ref - 1), Fn, 100 * (Fn / ref - 1), md.fixed.energy_residual[hh][0],
          seaway::testing::cylinder_drift_analytic(1.0, a));
      EXPECT_NEAR(Ff, ref, 0.02 * ref) << "kh " << k * h;
      EXPECT_NEAR(Fn, ref, 0.02 * ref) << "kh " << k * h;
      EXPECT_LT(md.fixed.energy_residual[hh][0], 0.01);
      // the drift is along β (axisymmetric body)
      EXPECT_LT(std::abs(F[0] * std::sin(b) - F[1] * std::cos(b)), 0.01 * ref);
      EXPECT_LT(std::abs(F[5]), 0.01 * ref * a);
    }
  }
}

// The deep limit: the standing cylinder in h = 10a (k₀h = 10 at ka 1: γ − 1 = 8e-8, the seabed
// invisible to the wave) against the deep-water MacCamy–Fuchs/Havelock drift, which the
// deep-water panel method meets within 1.5 % on its truncated cylinder (mean_drift_slow_test.cpp).
TEST(PanelMethodFiniteDepthCylinder, TenRadiiDeepIsTheDeepWaterDrift) {
  const double a = 1.0, h = 10.0, k = 1.0;
  PanelMethodOptions o;
  o.depth_m = h;
  o.zero_frequency = o.infinite_frequency = false;
  o.keep_potentials = true;
  o.headings_rad = {0.0};
  o.omegas_rad_s = {std::sqrt(kG * k * std::tanh(k * h))};
  // the deep-water test's levels down to 4 m (12, graded quadratically: z_j = −4 (j/12)²), then
  // three of 2 m to the seabed, where e^{2kz} < 3e-4 is left of the drift's integrands
  buoyancy::TriMesh m = standing_cylinder(a, h, 24, 15);
  for (auto& v : m.vertices)
    if (v.z() < 0.0 && v.z() > -h) {
      const double j = -v.z() / h * 15.0;
      v.z() = j <= 12.0 ? -4.0 * (j / 12.0) * (j / 12.0) : -4.0 - 2.0 * (j - 12.0);
    }
  const PanelResult r = solve_panel_method(m, Eigen::Vector3d::Zero(), o, "cyl");
  const MeanDrift md = mean_drift(drift_input(r, o), MeanDriftOptions{}, "cyl");
  const double deep = seaway::testing::cylinder_drift_analytic(1.0, a);
  const double Ff = md.fixed.far_field[0][0][0], Fn = md.fixed.near_field[0][0][0];
  std::printf(
      "standing cylinder ka 1, h = 10a (%zu panels, %.1f s): deep-water analytic %.2f, far %.2f "
      "(%+.2f%%), near %.2f (%+.2f%%), optical residual %.2e\n",
      r.panels, r.assembly_s + r.solve_s + r.post_s, deep, Ff, 100 * (Ff / deep - 1), Fn,
      100 * (Fn / deep - 1), md.fixed.energy_residual[0][0]);
  EXPECT_NEAR(Ff, deep, 0.015 * deep);
  EXPECT_NEAR(Fn, deep, 0.015 * deep);
}

// The free floating hemisphere in finite depth (bundled hemisphere_panel, R 5 m, h = 2R = 10 m,
// head seas, through panel_method(hull, …) as a hull's database is made): far field against near
// field, fixed and free, surge. As in deep water (mean_drift_slow_test.cpp) the free body's two
// evaluations are the fixed body's discretisations with the radiation added: asserted |near −
// far| ≤ the fixed body's |near − far| + 1 % of the larger drift; the fixed body within 3 %.
TEST(PanelMethodFiniteDepthCylinder, FreeHemisphereDriftFarAgainstNearField) {
  const buoyancy::Hull hull = config::load_hull("hemisphere_panel");
  PanelMethodOptions o;
  // (measured also at 0.7 and 1.3 rad/s: fixed −0.04 / +0.63 %, free −0.74 / −0.56 %; each ω
  // costs about 4 s here, most pairs in the integral region R < h/2 of the Green function)
  o.omegas_rad_s = {1.0, 1.5};
  o.headings_rad = {std::numbers::pi};
  o.zero_frequency = o.infinite_frequency = false;
  o.depth_m = 10.0;
  const Database db = panel_method(hull, o);
  const SpeedData& sd = db.speeds[0];
  ASSERT_EQ(sd.drift_far_field.size(), 1u);
  for (std::size_t i = 0; i < o.omegas_rad_s.size(); ++i) {
    const double ff = -sd.drift_far_field[0][i][0], nf = -sd.drift_near_field[0][i][0];
    const double fx = -sd.drift_far_field_fixed[0][i][0], nx = -sd.drift_near_field_fixed[0][i][0];
    std::printf(
        "hemisphere h = 2R, w %.2f: fixed far %.1f near %.1f (%+.2f%%)  free far %.1f near %.1f "
        "(%+.2f%%)  free heave near %.1f\n",
        o.omegas_rad_s[i], fx, nx, 100 * (nx / fx - 1), ff, nf, 100 * (nf / ff - 1),
        sd.drift_near_field[0][i][2]);
    EXPECT_GT(fx, 0.0);
    EXPECT_NEAR(nx, fx, 0.03 * fx);
    EXPECT_NEAR(nf, ff, std::abs(nx - fx) + 0.01 * std::max(std::abs(fx), std::abs(ff)))
        << "free body, w " << o.omegas_rad_s[i];
  }
}

}  // namespace
