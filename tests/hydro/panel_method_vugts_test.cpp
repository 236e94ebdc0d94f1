// ctest-labels: physics slow
// Vugts' semicircle by the 3D panel method (hydro/panel_method.h, issue 25): a long horizontal
// circular cylinder of radius R, axis along x in the waterline (half immersed), closed ends,
// heaving and swaying. Its sectional added mass and damping per unit length against Vugts
// (1968), Int. Shipbuilding Progress 15:251 (digitised, assets/reference/
// vugts1968_semicircle_coefficients.csv, reading error 1–3 %) and against seaway's 2D close-fit
// section solver (hydro/section_solver.h, 80 panels on the half section, itself within 0.3–0.7 %
// of Ursell's multipole solution in tests/hydro/section_solver_test.cpp).
//
// The sectional value is the difference of two lengths, a(ω) = [A(L₂) − A(L₁)] / (L₂ − L₁)
// (the same for B). Why not the pressure on a middle slice: each end radiates a ring wave
// whose amplitude at the midsection, L/2 away, falls only like (K L)^(−½) (the Fresnel-zone
// argument: the end's strip of width √(L/K) acts coherently), so the middle slice of a body
// 20 R long differs from the 2D value by O(10 %) in the swell range (K R ≈ 0.3). The total force
// integrates those end waves along the body into an end contribution that tends to a constant
// (a Fresnel integral) plus an oscillating remainder O((K L)^(−½)/K); the difference of two
// lengths cancels the constant, leaving that remainder divided by L₂ − L₁.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "hydro/panel_method.h"
#include "hydro/section_solver.h"
#include "tests/support/csv.h"

namespace {

using namespace seaway;
using namespace seaway::hydro;
constexpr double kPi = std::numbers::pi;
constexpr double kR = 1.0, kRho = 1025.0, kG = 9.81;

// A closed circular cylinder, axis along x through (0, 0, 0) (so half of it is below the
// waterline), length L, `half` chords on each half circle and `stations` along the length;
// mirror-symmetric triangle by triangle about y = 0 and x = 0 (the quads' diagonals mirror,
// the ends are fans about the axis), so the solver reduces it by both planes.
buoyancy::TriMesh horizontal_cylinder(double L, int half, int stations) {
  buoyancy::TriMesh m;
  const int nc = 2 * half;  // around the whole circle
  // ring vertices: θ_k = k π / half, y = R cos θ, z = R sin θ (k = 0 and half on z = 0)
  auto vid = [&](int j, int k) { return std::uint32_t(j * nc + (k % nc)); };
  for (int j = 0; j <= stations; ++j) {
    const double x = -L / 2 + L * j / stations;
    for (int k = 0; k < nc; ++k) {
      const double th = kPi * k / half;
      m.vertices.emplace_back(x, kR * std::cos(th), kR * std::sin(th));
    }
  }
  for (int j = 0; j < stations; ++j)
    for (int k = 0; k < nc; ++k) {
      const std::uint32_t a = vid(j, k), b = vid(j, k + 1), c = vid(j + 1, k + 1),
                          d = vid(j + 1, k);
      // outward: θ increases counter-clockwise about +x, so (a, b, c) faces out
      const double xc = -L / 2 + L * (j + 0.5) / stations;
      const double yc = std::cos(kPi * (k + 0.5) / half);
      if ((xc > 0) == (yc > 0)) {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      } else {
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({b, c, d});
      }
    }
  // end fans: centres on the axis
  const std::uint32_t c0 = std::uint32_t(m.vertices.size());
  m.vertices.emplace_back(-L / 2, 0.0, 0.0);
  m.vertices.emplace_back(L / 2, 0.0, 0.0);
  for (int k = 0; k < nc; ++k) {
    m.triangles.push_back({c0, vid(0, k + 1), vid(0, k)});                    // normal −x
    m.triangles.push_back({c0 + 1, vid(stations, k), vid(stations, k + 1)});  // normal +x
  }
  return m;
}

struct Coeffs {
  std::vector<double> a33, b33, a22, b22;  // per ω
};

Coeffs solve_length(double L, int half, double dx, const std::vector<double>& omegas) {
  PanelMethodOptions o;
  o.omegas_rad_s = omegas;
  o.headings_rad = {kPi / 2};
  o.zero_frequency = o.infinite_frequency = false;
  o.mean_drift = false;
  // the lid (irregular frequencies) of 2.5 m triangles: without it A33 moves by −2 % at x 1.25;
  // 2.5 m instead of 1 m moves nothing by more than 0.4 % (A22 at x 1.3) and makes the L = 40 R
  // lid 376 triangles instead of 1160 (the test 25 % faster)
  o.lid_panel_m = 2.5 * kR;
  const int stations = 2 * int(std::lround(L / dx / 2));  // even: a station at x = 0
  const PanelResult r = solve_panel_method(horizontal_cylinder(L, half, stations),
                                           Eigen::Vector3d::Zero(), o, "cylinder");
  std::printf("L %.0f R: %zu wetted panels, lid %zu, symmetry '%s', %.1f s\n", L / kR, r.panels,
              r.lid_panels, r.symmetry.c_str(), r.assembly_s + r.solve_s);
  Coeffs c;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    c.a33.push_back(r.added_mass[i](2, 2));
    c.b33.push_back(r.damping[i](2, 2));
    c.a22.push_back(r.added_mass[i](1, 1));
    c.b22.push_back(r.damping[i](1, 1));
  }
  return c;
}

// linear interpolation in a digitised curve (x ascending within one mode and quantity)
double vugts(const seaway::testing::CsvTable& t, const std::string& mode, const std::string& q,
             double x) {
  const auto cm = t.col("mode"), cq = t.col("quantity"), cx = t.col("x"), cv = t.col("value");
  double x0 = -1, v0 = 0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.text[r][cm] != mode || t.text[r][cq] != q) continue;
    const double x1 = t.rows[r][cx], v1 = t.rows[r][cv];
    if (x1 >= x && x0 >= 0) return v0 + (v1 - v0) * (x - x0) / (x1 - x0);
    x0 = x1;
    v0 = v1;
  }
  return NAN;
}

TEST(PanelMethodVugts, LongHorizontalCylinderHasVugtsSectionalCoefficients) {
  const auto t = seaway::testing::read_csv(
      seaway::testing::reference("vugts1968_semicircle_coefficients.csv"));
  // x = ω √(R/g)
  // (x 1.5 was measured once, docs/validation.md §6f; left out for time: the test is 5 × two
  // solves of 1968 + 336 and 3888 + 1160 unknowns reduced by 4)
  const std::vector<double> xs = {0.5, 0.7, 0.9, 1.1, 1.3};
  std::vector<double> omegas;
  for (double x : xs) omegas.push_back(x * std::sqrt(kG / kR));
  // 24 chords on the half circle (0.13 R), stations 0.5 R (the axial size hardly matters: 0.4 →
  // 0.2 R moves nothing by more than 0.3 %; the circumferential one does: 12 → 24 chords moves
  // B33 at x 1.25 from +7.6 to +2.9 %), lengths 20 R and 40 R (10 R and 20 R leave A33 −14 % at
  // x 0.5, where K L₁ = 2.5: the end waves are not yet a constant)
  const int half = 24;
  const double dx = 0.5 * kR, L1 = 20 * kR, L2 = 40 * kR;
  const Coeffs c1 = solve_length(L1, half, dx, omegas), c2 = solve_length(L2, half, dx, omegas);
  const double an = kRho * kPi * kR * kR / 2, bn = an / std::sqrt(kR / kG);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double x = xs[i], dl = L2 - L1;
    const double a33 = (c2.a33[i] - c1.a33[i]) / dl / an, b33 = (c2.b33[i] - c1.b33[i]) / dl / bn;
    const double a22 = (c2.a22[i] - c1.a22[i]) / dl / an, b22 = (c2.b22[i] - c1.b22[i]) / dl / bn;
    // the long body's own per-length values (end effects included), to show what cancels
    const double a33l = c2.a33[i] / L2 / an, b33l = c2.b33[i] / L2 / bn;
    const SectionCoefficients s =
        section_coefficients(semicircle_section(kR, 80), omegas[i], kRho, kG);
    const double s33 = s.a33 / an, sb33 = s.b33 / bn, s22 = s.a22 / an, sb22 = s.b22 / bn;
    const double v33 = vugts(t, "heave", "A_nd", x), vb33 = vugts(t, "heave", "B_nd", x);
    const double v22 = vugts(t, "sway", "A_nd", x), vb22 = vugts(t, "sway", "B_nd", x);
    // the goal: 5 % of Vugts (x ≤ 1.3, where the digitised curves are reliable; at
    // x 1.5, B33 0.135, Vugts' point is 4.4 % below the 2D solver, docs/validation.md §6f)
    if (x <= 1.3) {
      EXPECT_NEAR(a33, v33, 0.05 * v33) << x;
      EXPECT_NEAR(b33, vb33, 0.05 * vb33) << x;
      EXPECT_NEAR(a22, v22, 0.05 * v22) << x;
      EXPECT_NEAR(b22, vb22, 0.05 * vb22) << x;
    }
    // the 2D solver (close to Ursell): measured within 3.5 % (A33 at x 0.5, the end waves'
    // remainder), 2.3 % elsewhere
    EXPECT_NEAR(a33, s33, 0.04 * s33) << x;
    EXPECT_NEAR(b33, sb33, 0.04 * sb33) << x;
    EXPECT_NEAR(a22, s22, 0.04 * s22) << x;
    EXPECT_NEAR(b22, sb22, 0.04 * sb22) << x;
    std::printf(
        "vugts x %.3f  A33 3D %.4f 2D %.4f Vugts %.4f  B33 3D %.4f 2D %.4f Vugts %.4f  A22 3D "
        "%.4f 2D %.4f Vugts %.4f  B22 3D %.4f 2D %.4f Vugts %.4f  (A33/L %.4f B33/L %.4f)\n",
        x, a33, s33, v33, b33, sb33, vb33, a22, s22, v22, b22, sb22, vb22, a33l, b33l);
  }
}

}  // namespace
