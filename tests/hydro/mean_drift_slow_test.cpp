// ctest-labels: slow physics
// Mean drift forces (hydro/mean_drift.h) from the panel method on bodies with known answers, at
// mesh sizes that take seconds (label slow): a fixed deep-draft vertical circular cylinder against
// the bottom-mounted cylinder's analytic drift in deep water (MacCamy & Fuchs 1954 diffraction,
// Havelock 1940 far-field form; the Bessel–Hankel series is implemented here, independently of
// the panel code), the short-wave limit of a wall-sided box, and far field against near field on
// the floating hemisphere, free and fixed. (Fast checks: mean_drift_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "buoyancy/hull_generators.h"
#include "buoyancy/hydrostatics.h"
#include "config/hull_json.h"
#include "hydro/mean_drift.h"
#include "hydro/panel_method.h"
#include "tests/support/cylinder_drift.h"

namespace {

using namespace seaway;
using namespace seaway::hydro;
using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1025.0, kG = 9.81;

// the bottom-mounted cylinder's analytic drift: tests/support/cylinder_drift.h (MacCamy & Fuchs
// 1954, Havelock 1940)
using seaway::testing::cylinder_drift_analytic;

// The vertical cylinder at draft `draft`, `levels` panels from the waterline to the bottom
// graded towards the waterline: the level boundaries z_j = −T (j/levels)^grading (grading 1:
// uniform). The wave field and the drift's integrands decay like e^{Kz} and e^{2Kz}: with
// uniform levels of 0.5 m at ka 2 (K h = 1) the waterline panels cannot resolve them (the far
// field was −9.5 % there); quadratic grading makes the top panel T/levels² (K h = 0.06 at ka 2)
// and puts the coarse panels where nothing is left of the wave.
buoyancy::TriMesh cylinder_W(double a, double draft, int segments, int levels, int rings,
                             double grading = 1.0) {
  buoyancy::CylinderParams p;
  p.radius_m = a;
  p.height_m = draft + draft / levels * 2;  // two levels above the waterline
  p.segments = segments;
  p.levels = levels + 2;
  p.rings = rings;
  buoyancy::TriMesh m = buoyancy::make_cylinder(p);
  buoyancy::transform_mesh(m, 1.0, Eigen::Vector3d(0, 0, -draft));
  // a monotone map of z on the wall (the wall stays a wall; the bottom and the part above the
  // waterline do not move)
  for (auto& v : m.vertices)
    if (v.z() < 0.0 && v.z() > -draft) v.z() = -draft * std::pow(-v.z() / draft, grading);
  return m;
}

TEST(MeanDrift, AnalyticCylinderSeriesHasTheShortWaveLimit) {
  // geometric optics: full reflection on the lit half, F̄ → (2/3) ρ g A² a (e.g. Faltinsen 1990,
  // "Sea loads on ships and offshore structures", §5.3)
  const double a = 1.0;
  const double f40 = cylinder_drift_analytic(40.0, a) / (kRho * kG * a);
  std::printf("cylinder drift / (rho g a): ka 0.5 %.4f, 1 %.4f, 2 %.4f, 40 %.4f\n",
              cylinder_drift_analytic(0.5, a) / (kRho * kG * a),
              cylinder_drift_analytic(1.0, a) / (kRho * kG * a),
              cylinder_drift_analytic(2.0, a) / (kRho * kG * a), f40);
  EXPECT_NEAR(f40, 2.0 / 3.0, 0.02);
}

TEST(MeanDrift, FixedDeepCylinderAgainstMacCamyFuchs) {
  const double a = 1.0, T = 4.0;
  PanelMethodOptions o;
  o.keep_potentials = true;
  o.zero_frequency = o.infinite_frequency = false;
  const std::vector<double> kas = {1.0, 2.0};
  for (double ka : kas) o.omegas_rad_s.push_back(std::sqrt(ka / a * kG));
  o.headings_rad = {0.0, kPi / 3};
  const PanelResult r =
      solve_panel_method(cylinder_W(a, T, 24, 12, 3, 2.0), Eigen::Vector3d::Zero(), o, "cyl");
  MeanDriftOptions d;
  const MeanDrift md = mean_drift(drift_input(r, o), d, "cyl");
  std::printf("cylinder: %zu panels, lid %zu, solve %.2f s\n", r.panels, r.lid_panels,
              r.assembly_s + r.solve_s);
  // measured on this 696-panel mesh (24 segments, 12 levels graded quadratically to 4 m;
  // docs/validation.md §6d): far field −0.67 % (ka 1), −0.98 % (ka 2); near field −0.92 %,
  // −0.06 %. (On 24 × 8 uniform levels, 504 panels, the far field was −2.5 % and −9.5 %: the
  // waterline panels' height, K h = 1 at ka 2, not the panel count.) The tolerances are the
  // largest measured error with a margin of 0.5 %, inside the 2 % goal.
  const double tol_far[2] = {0.015, 0.015}, tol_near[2] = {0.015, 0.015};
  for (std::size_t h = 0; h < o.headings_rad.size(); ++h)
    for (std::size_t i = 0; i < kas.size(); ++i) {
      const double ref = cylinder_drift_analytic(kas[i], a);
      const double b = o.headings_rad[h];
      const Vector6d& F = md.fixed.far_field[h][i];
      const Vector6d& N = md.fixed.near_field[h][i];
      const double Ff = F[0] * std::cos(b) + F[1] * std::sin(b);
      const double Fn = N[0] * std::cos(b) + N[1] * std::sin(b);
      std::printf(
          "ka %.2f beta %.2f analytic %.1f far %.1f (%+.2f%%) near %.1f (%+.2f%%) Mz %.3g  energy "
          "%.2e\n",
          kas[i], b, ref, Ff, 100 * (Ff / ref - 1), Fn, 100 * (Fn / ref - 1), F[5],
          md.fixed.energy_residual[h][i]);
      EXPECT_NEAR(Ff, ref, tol_far[i] * ref);
      EXPECT_NEAR(Fn, ref, tol_near[i] * ref);
      // axisymmetric body: the drift is along β, no moment about the axis
      EXPECT_LT(std::abs(F[0] * std::sin(b) - F[1] * std::cos(b)), 0.01 * ref);
      EXPECT_LT(std::abs(F[5]), 0.01 * ref * a);
    }
}

// A fixed wall-sided box in head seas: as the waves shorten the bow face reflects them fully and
// the drift tends to ½ ρ g A² B (2D reflection, per unit amplitude squared: ½ ρ g B; e.g.
// Faltinsen 1990 §5.3). The trend is checked.
TEST(MeanDrift, FixedBoxTendsToFullReflection) {
  buoyancy::BoxParams p;
  p.length_m = 1.0;
  p.beam_m = 2.0;
  p.depth_m = 1.5;
  p.nx = 4;
  p.ny = 8;
  p.nz = 6;
  buoyancy::TriMesh m = buoyancy::make_box(p);
  buoyancy::transform_mesh(m, 1.0, Eigen::Vector3d(0, 0, -1.0));  // draft 1 m
  PanelMethodOptions o;
  o.keep_potentials = true;
  o.zero_frequency = o.infinite_frequency = false;
  const std::vector<double> KB = {1.0, 2.0, 4.0, 8.0};
  for (double kb : KB) o.omegas_rad_s.push_back(std::sqrt(kb / p.beam_m * kG));
  o.headings_rad = {kPi};
  const PanelResult r = solve_panel_method(m, Eigen::Vector3d::Zero(), o, "box");
  const MeanDrift md = mean_drift(drift_input(r, o), MeanDriftOptions{}, "box");
  const double full = 0.5 * kRho * kG * p.beam_m;
  double last = 0.0;
  for (std::size_t i = 0; i < KB.size(); ++i) {
    const Vector6d& F = md.fixed.far_field[0][i];
    const Vector6d& N = md.fixed.near_field[0][i];
    std::printf(
        "box KB %.1f: far Fx/(rho g B/2) %.3f near %.3f  Fy %.2g Mz %.2g (near %.2g %.2g)  energy "
        "%.1e\n",
        KB[i], -F[0] / full, -N[0] / full, F[1], F[5], N[1], N[5], md.fixed.energy_residual[0][i]);
    // head seas: the waves travel to −x, the drift pushes the box that way
    EXPECT_LT(F[0], 0.0);
    // measured (256 panels): far 0.13, 0.86, 1.08, 0.98; near 0.17, 0.85, 1.14, 1.00 of ½ρgB at
    // KB 1, 2, 4, 8 — rising to KB 4, then about full reflection (edge diffraction of the short
    // box and 6 panels per wavelength at KB 8 keep it from being exact)
    if (KB[i] <= 4.0) {
      EXPECT_GT(-F[0], 1.2 * last) << "KB " << KB[i];
    }
    if (KB[i] >= 4.0) {
      EXPECT_NEAR(-F[0], full, 0.15 * full) << "KB " << KB[i];
      EXPECT_NEAR(-N[0], full, 0.15 * full) << "KB " << KB[i];
    }
    last = -F[0];
  }
}

// The bundled panel-method hemisphere (R 5 m, 480 panels), fixed and floating freely, beam and
// head seas: far field (momentum) against near field (pressure). Fixed: measured within 1.2 % up
// to 1.5 rad/s (ka 1.15), 2.2 / 3.4 % at 1.7 / 2.0 rad/s (ka 1.5 / 2, where the 1 m waterline
// panels have K h 0.3–0.4: docs/physics.md "Kochin integrals on the panels"). Free: the same two
// discretisations of the same mean force with the body's radiation added, so they can agree no
// better than the fixed body's on the same mesh: asserted |near − far| ≤ the fixed body's
// |near − far| at that ω + 1 % of the larger drift (the free drift near the heave and pitch
// resonances, 1.3–1.7 rad/s, is the small sum of terms of ±50 000 N/m², so that 1 % is of the
// terms' scale, not of a tolerance). Measured: −0.4 % at 1.3, +0.8 / +2.4 / +2.4 % at 1.5 / 1.7
// / 2.0 rad/s. (Before valid25 the free near field was +2600 % at 1.3 rad/s: Eigen's complex
// cross product conjugates, which turned α × (x − G) into its conjugate; hydro/mean_drift.cpp.)
// The free far field obeys the optical theorem and vanishes in long waves, where the body follows
// the water.
TEST(MeanDrift, HemisphereFarFieldAgreesWithNearFieldFixedAndFree) {
  const buoyancy::Hull hull = config::load_hull("hemisphere_panel");
  PanelMethodOptions o;
  o.omegas_rad_s = {0.7, 1.0, 1.3, 1.5, 1.7, 2.0};
  o.headings_rad = {kPi / 2, kPi};
  o.zero_frequency = o.infinite_frequency = false;
  const Database db = panel_method(hull, o);
  const SpeedData& sd = db.speeds[0];
  ASSERT_EQ(sd.drift_far_field.size(), 2u);
  for (std::size_t h = 0; h < 2; ++h)
    for (std::size_t i = 0; i < o.omegas_rad_s.size(); ++i) {
      const double b = o.headings_rad[h];
      auto along = [&](const Vector6d& F) { return F[0] * std::cos(b) + F[1] * std::sin(b); };
      const double ff = along(sd.drift_far_field[h][i]), nf = along(sd.drift_near_field[h][i]);
      const double fx = along(sd.drift_far_field_fixed[h][i]),
                   nx = along(sd.drift_near_field_fixed[h][i]);
      std::printf(
          "hemisphere w %.2f beta %.0f: fixed far %.1f near %.1f (%+.2f%%)  free far %.1f near "
          "%.1f (%+.2f%%)\n",
          o.omegas_rad_s[i], b * 180 / kPi, fx, nx, 100 * (nx / fx - 1), ff, nf,
          100 * (nf / ff - 1));
      EXPECT_GT(fx, 0.0);
      EXPECT_NEAR(nx, fx, (o.omegas_rad_s[i] <= 1.5 ? 0.02 : 0.04) * fx);
      EXPECT_GE(ff, -1e-3 * fx);
      EXPECT_NEAR(nf, ff, std::abs(nx - fx) + 0.01 * std::max(std::abs(fx), std::abs(ff)))
          << "free body, w " << o.omegas_rad_s[i];
    }
  // long waves (ka 0.25): the free body moves with the wave and scatters almost nothing
  EXPECT_LT(std::abs(sd.drift_far_field[1][0][0]),
            0.01 * std::abs(sd.drift_far_field_fixed[1][0][0]));
}

// The free floating hemisphere's vertical drift (heave) with and without Pinkster's term V, head
// seas. There is no far-field answer for heave, and no published vertical drift of the floating
// hemisphere is in shared/reference (none is compared with). What is checked: term V of this
// axisymmetric body with G on its axis is the closed form −¼ ρ g A_wp z_G (|α₁|² + |α₂|²)
// (hydro/mean_drift.h with r_B and the waterplane centroid on the axis: only Q₃₃ = −¼(|α₁|² +
// |α₂|²) survives), A_wp = πR² within the 1 % of the polygonal waterline; and in head seas its roll
// and the roll of the whole near field vanish (≤ 0.3 % of |V₃| R and 1 % of the pitch drift, the
// mesh is not exactly mirror-symmetric). The numbers, with and without term V, are printed for
// docs/validation.md §6d. (Its exactness is tests/hydro/mean_drift_hydrostatic_test.cpp.)
TEST(MeanDrift, FreeHemisphereVerticalDriftWithTermV) {
  const buoyancy::Hull hull = config::load_hull("hemisphere_panel");
  const buoyancy::Equilibrium eq = buoyancy::solve_equilibrium(hull.mesh_H, hull.mass_kg, hull.cg_H,
                                                               hull.water_density_kg_m3, kG);
  const Eigen::Isometry3d pose = buoyancy::attitude_pose(eq.hydrostatics.attitude);
  buoyancy::TriMesh mesh_W = hull.mesh_H;
  for (auto& v : mesh_W.vertices) v = pose * v;
  const Eigen::Vector3d G_W = pose * hull.cg_H;
  PanelMethodOptions o;
  o.omegas_rad_s = {0.5, 0.7, 1.0, 1.3, 1.5, 1.7, 2.0};
  o.headings_rad = {kPi};
  o.zero_frequency = o.infinite_frequency = false;
  o.keep_potentials = true;
  o.density_kg_m3 = hull.water_density_kg_m3;
  const PanelResult r = solve_panel_method(mesh_W, G_W, o, "hemisphere");
  Matrix6d T = Matrix6d::Zero();
  T.block<3, 3>(0, 0) = T.block<3, 3>(3, 3) = pose.linear();
  MeanDriftOptions d;
  d.has_mass = true;
  d.mass = T * hull.mass_matrix() * T.transpose();
  d.stiffness = eq.hydrostatics.stiffness;
  const MeanDrift with = mean_drift(drift_input(r, o), d, "hemisphere");
  d.second_order_rotation = false;
  const MeanDrift without = mean_drift(drift_input(r, o), d, "hemisphere");
  double R = 0.0;  // the waterline radius
  for (const auto& v : mesh_W.vertices)
    if (std::abs(v.z()) < 1e-6) R = std::max(R, std::hypot(v.x() - G_W.x(), v.y() - G_W.y()));
  const double rho = hull.water_density_kg_m3;
  for (std::size_t i = 0; i < o.omegas_rad_s.size(); ++i) {
    const Vector6d& N = with.free.near_field[0][i];
    const Vector6d& N0 = without.free.near_field[0][i];
    const Vector6d& V = with.free.near_field_rotation[0][i];
    const Vector6c& xi = with.free.motions[0][i];
    const double closed =
        -0.25 * rho * kG * kPi * R * R * G_W.z() * (std::norm(xi[3]) + std::norm(xi[4]));
    std::printf(
        "free hemisphere w %.2f: |xi3| %.3f |xi5| %.4f  heave near field %.1f N/m2 (without term V "
        "%.1f; term V %.1f, closed form %.1f)  pitch %.1f (without V %.1f) roll %.2g  fixed heave "
        "%.1f\n",
        o.omegas_rad_s[i], std::abs(xi[2]), std::abs(xi[4]), N[2], N0[2], V[2], closed, N[4], N0[4],
        N[3], with.fixed.near_field[0][i][2]);
    EXPECT_NEAR(V[2], closed, 0.01 * std::abs(closed) + 1e-9);
    EXPECT_NEAR(N[2] - N0[2], V[2], 1e-9 * std::max(1.0, std::abs(N[2])));
    // (the mesh is not exactly mirror-symmetric: small roll and yaw motions, and term V's roll
    // from the pitch × yaw product, measured ≤ 1.4e-3 of |V₃| R)
    EXPECT_LT(std::abs(V[3]), 3e-3 * std::max(1.0, std::abs(V[2]) * R));
    EXPECT_LT(std::abs(N[3]), 0.01 * std::max(std::abs(N[4]), 1.0));
    // the horizontal components do not see term V, nor (the body at equilibrium, r_B under G)
    // the yaw moment beyond the equilibrium's round-off (measured ≤ 4e-19 of the heave)
    EXPECT_EQ(N[0], N0[0]);
    EXPECT_EQ(N[1], N0[1]);
    EXPECT_LT(std::abs(V[5]), 1e-6 * std::max(1.0, std::abs(V[2]) * R));
  }
}

}  // namespace
