// ctest-labels: unit physics
// The panel method in finite depth (hydro/panel_method.h, depth_m; the Green function of
// hydro/green_function_depth.h; the standing cylinder against MacCamy & Fuchs is in
// panel_method_depth_slow_test.cpp):
// - a floating hemisphere in water ten radii deep against the same hemisphere in deep water,
//   and at h = 2a the Haskind and far-field energy checks;
// - port/starboard and fore/aft symmetry reduce the finite-depth system to the same answer;
// - a wetted mesh below the seabed is refused, with one line.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>

#include "buoyancy/hull_generators.h"
#include "buoyancy/mesh.h"
#include "core/error.h"
#include "hydro/panel_method.h"
#include "tests/support/mirrored_mesh.h"

namespace {

using namespace seaway;
using namespace seaway::hydro;
using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1025.0, kG = 9.81;

// an exactly mirror-symmetric copy of m (the x > 0, y > 0 quarter mirrored twice)
buoyancy::TriMesh quarter_mirrored(const buoyancy::TriMesh& m) {
  return seaway::testing::mirrored_mesh(m, true);
}

buoyancy::TriMesh hemisphere_W(double R, int segments, int rings) {
  buoyancy::HemisphereParams p;
  p.radius_m = R;
  p.deck_above_m = 0.2 * R;
  p.segments = segments;
  p.rings = rings;
  buoyancy::TriMesh m = buoyancy::make_hemisphere(p);
  buoyancy::transform_mesh(m, 1.0, Eigen::Vector3d(0, 0, -R));  // flat face on z = 0
  return quarter_mirrored(m);
}

TEST(PanelMethodFiniteDepth, HemisphereTenRadiiDeepAgreesWithDeepWater) {
  const double a = 1.0;
  PanelMethodOptions o;
  o.zero_frequency = false;
  o.headings_rad = {kPi};
  for (double ka : {0.5, 1.0, 2.0}) o.omegas_rad_s.push_back(std::sqrt(ka / a * kG));
  const buoyancy::TriMesh mesh = hemisphere_W(a, 16, 5);
  const PanelResult deep = solve_panel_method(mesh, Eigen::Vector3d::Zero(), o, "hemisphere");
  o.depth_m = 10.0 * a;
  const PanelResult fin = solve_panel_method(mesh, Eigen::Vector3d::Zero(), o, "hemisphere");
  // at h = 10a and ka ≥ 0.5 the depth is Kh ≥ 5 (tanh Kh = 1 − 9e-5): the incident wave and the
  // propagating mode differ from deep water by e^{−2Kh} ≤ 5e-5; the seabed's near field (its
  // images at ≥ 2h − 2a = 18a) changes A by the order of the dipole image (a/2h)³ ≈ 1e-4. Allowed:
  // 1e-3 of the largest term of each matrix.
  const double m = kRho * 2.0 / 3.0 * kPi * a * a * a;
  for (std::size_t i = 0; i < o.omegas_rad_s.size(); ++i) {
    const double w = o.omegas_rad_s[i];
    const double dA = (fin.added_mass[i] - deep.added_mass[i]).cwiseAbs().maxCoeff() / m;
    const double dB = (fin.damping[i] - deep.damping[i]).cwiseAbs().maxCoeff() / (m * w);
    const Vector6c Xd = deep.froude_krylov[0][i] + deep.scattered[0][i];
    const Vector6c Xf = fin.froude_krylov[0][i] + fin.scattered[0][i];
    const double dX = (Xf - Xd).cwiseAbs().maxCoeff() / Xd.cwiseAbs().maxCoeff();
    std::printf("hemisphere h = 10a, ka %.1f: |dA|/m %.2e |dB|/(m w) %.2e |dX|/|X| %.2e\n",
                w * w * a / kG, dA, dB, dX);
    EXPECT_LT(dA, 1e-3);
    EXPECT_LT(dB, 1e-3);
    EXPECT_LT(dX, 1e-3);
  }
  const double dAinf = (fin.added_mass_inf - deep.added_mass_inf).cwiseAbs().maxCoeff() / m;
  std::printf("hemisphere h = 10a: |dA(inf)|/m %.2e\n", dAinf);
  EXPECT_LT(dAinf, 1e-3);
}

TEST(PanelMethodFiniteDepth, HemisphereModerateDepthHaskindAndEnergy) {
  const double a = 1.0, h = 2.0;
  PanelMethodOptions o;
  o.depth_m = h;
  o.zero_frequency = false;
  o.headings_rad = {kPi, 3.0 * kPi / 4.0};
  for (double k0a : {0.5, 2.0}) {  // (and 1.0 when measured: docs/validation.md §6g)
    const double k = k0a / a;
    o.omegas_rad_s.push_back(std::sqrt(kG * k * std::tanh(k * h)));
  }
  // the mesh and tolerances of the deep-water check (tests/hydro/panel_method_test.cpp,
  // HemisphereCoarse: 24 × 6, far field 4 %, Haskind 2 %): finite depth must hold them too
  const PanelResult r =
      solve_panel_method(hemisphere_W(a, 24, 6), Eigen::Vector3d::Zero(), o, "hemisphere");
  for (std::size_t i = 0; i < o.omegas_rad_s.size(); ++i) {
    // energy: B_jj against the far-field radiated power (finite-depth Kochin function); surge
    // and heave (a hemisphere pitching about its centre makes no waves: B55 ≈ 0)
    for (int j : {0, 2}) {
      const double B = r.damping[i](j, j), Bf = r.damping_far_field[i](j, j);
      std::printf("h = 2a, omega %.3f: B%d%d %.4g far field %.4g (%+.2f%%)\n", o.omegas_rad_s[i],
                  j + 1, j + 1, B, Bf, 100 * (Bf / B - 1));
      EXPECT_NEAR(Bf, B, 0.04 * B) << "mode " << j + 1 << " omega " << o.omegas_rad_s[i];
    }
    // Haskind against the direct excitation: the forces (the hemisphere's moments about its
    // centre vanish)
    for (std::size_t hd = 0; hd < o.headings_rad.size(); ++hd) {
      const Vector6c X = r.froude_krylov[hd][i] + r.scattered[hd][i];
      const Vector6c Xh = r.haskind[hd][i];
      for (int k = 0; k < 3; ++k) {
        std::printf("  heading %zu X%d %.4g Haskind %.4g\n", hd, k + 1, std::abs(X[k]),
                    std::abs(Xh[k]));
        EXPECT_LT(std::abs(Xh[k] - X[k]), 0.02 * std::abs(X[k]) + 1e-6 * std::abs(X[2]))
            << "mode " << k + 1 << " heading " << hd << " omega " << o.omegas_rad_s[i];
      }
    }
    // A and B symmetric
    EXPECT_LT((r.added_mass[i] - r.added_mass[i].transpose()).cwiseAbs().maxCoeff(),
              1e-3 * r.added_mass[i].cwiseAbs().maxCoeff());
  }
}

TEST(PanelMethodFiniteDepth, SymmetryReducedSameAsFull) {
  const double h = 1.6;
  PanelMethodOptions o;
  o.depth_m = h;
  o.zero_frequency = false;
  o.headings_rad = {kPi, 2.5};
  o.omegas_rad_s = {1.5, 3.5};
  const buoyancy::TriMesh mesh = hemisphere_W(1.0, 12, 4);
  const PanelResult q = solve_panel_method(mesh, Eigen::Vector3d(0.1, 0.0, 0.0), o, "hemi");
  o.symmetry_reduce = false;
  const PanelResult f = solve_panel_method(mesh, Eigen::Vector3d(0.1, 0.0, 0.0), o, "hemi");
  EXPECT_EQ(q.symmetry.size(), 2u);  // both planes
  EXPECT_EQ(f.symmetry, "");
  double d = 0.0;
  for (std::size_t i = 0; i < o.omegas_rad_s.size(); ++i) {
    d = std::max(d, (q.added_mass[i] - f.added_mass[i]).cwiseAbs().maxCoeff() /
                        f.added_mass[i].cwiseAbs().maxCoeff());
    d = std::max(d, (q.damping[i] - f.damping[i]).cwiseAbs().maxCoeff() /
                        f.damping[i].cwiseAbs().maxCoeff());
    for (std::size_t hd = 0; hd < o.headings_rad.size(); ++hd) {
      const Vector6c a = q.froude_krylov[hd][i] + q.scattered[hd][i];
      const Vector6c b = f.froude_krylov[hd][i] + f.scattered[hd][i];
      d = std::max(d, (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff());
    }
  }
  d = std::max(d, (q.added_mass_inf - f.added_mass_inf).cwiseAbs().maxCoeff() /
                      f.added_mass_inf.cwiseAbs().maxCoeff());
  std::printf("finite depth: symmetry-reduced vs full, max relative difference %.2e\n", d);
  EXPECT_LT(d, 1e-10);
}

TEST(PanelMethodFiniteDepth, RefusesAMeshBelowTheSeabed) {
  PanelMethodOptions o;
  o.depth_m = 0.5;  // the hemisphere's radius is 1
  o.omegas_rad_s = {1.0};
  try {
    solve_panel_method(hemisphere_W(1.0, 8, 3), Eigen::Vector3d::Zero(), o, "hemi.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("hemi.json"), std::string::npos) << m;
    EXPECT_NE(m.find("depth_m"), std::string::npos) << m;
    EXPECT_NE(m.find("below the seabed"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

// A(0) in finite depth (hydro/panel_method.h, "A(0) in finite depth"): the hemisphere a = 1 m
// in h = 2a, against the ω → 0 limit of its A(ω) computed at small ω with the finite-depth
// Green function (an independent path: the wave-part function at finite K, its poles and
// radiation condition, none of the K = 0 function). Surge, roll, pitch and the surge–pitch
// coupling exist (no net flux: the waterplane's centroid under G); heave's does not, and the
// database lists its entry as undefined.
TEST(PanelMethodFiniteDepth, ZeroFrequencyAddedMassIsTheLowFrequencyLimit) {
  const double a = 1.0, h = 2.0 * a;
  const buoyancy::TriMesh mesh = hemisphere_W(a, 16, 5);
  PanelMethodOptions o;
  o.depth_m = h;
  o.infinite_frequency = false;
  o.zero_frequency = true;
  o.headings_rad = {kPi};
  const std::vector<double> k0h = {0.2, 0.1, 0.05};
  for (auto it = k0h.rbegin(); it != k0h.rend(); ++it) {
    const double k = *it / h;
    o.omegas_rad_s.push_back(std::sqrt(kG * k * std::tanh(k * h)));
  }
  const PanelResult r = solve_panel_method(mesh, Eigen::Vector3d::Zero(), o, "hemisphere");
  const double m = kRho * 2.0 / 3.0 * kPi * a * a * a;
  const Matrix6d& A0 = r.added_mass_zero;
  const std::vector<std::pair<int, int>> pairs = {{0, 0}, {3, 3}, {4, 4}, {0, 4}};
  std::printf("hemisphere h = 2a: A(0)/m surge %.5f roll %.5f pitch %.5f surge-pitch %.5f\n",
              A0(0, 0) / m, A0(3, 3) / m, A0(4, 4) / m, A0(0, 4) / m);
  std::vector<double> err(3);
  for (std::size_t i = 0; i < 3; ++i) {
    const Matrix6d& A = r.added_mass[2 - i];  // k₀h = 0.2, 0.1, 0.05
    double e = 0.0;
    for (auto [k, j] : pairs) e = std::max(e, std::abs(A(k, j) - A0(k, j)) / m);
    err[i] = e;
    std::printf(
        "  k0h %.3f: A/m surge %.5f roll %.5f pitch %.5f surge-pitch %.5f heave %.4f  max |A - "
        "A(0)|/m %.2e\n",
        k0h[i], A(0, 0) / m, A(3, 3) / m, A(4, 4) / m, A(0, 4) / m, A(2, 2) / m, e);
  }
  // measured: max |A − A(0)|/m 6.6e-3, 2.0e-3, 5.7e-4 at k₀h 0.2, 0.1, 0.05 (≈ k₀^1.8); the
  // Richardson limit of the three, with the order they show, is A(0) within 1e-5 m
  EXPECT_GT(err[0] / err[1], 3.0);
  EXPECT_GT(err[1] / err[2], 3.0);
  const double p = std::log2(err[1] / err[2]);
  for (auto [k, j] : pairs) {
    const double a1 = r.added_mass[1](k, j), a2 = r.added_mass[0](k, j);  // k₀h 0.1, 0.05
    const double lim = a2 - (a1 - a2) / (std::pow(2.0, p) - 1.0);
    EXPECT_NEAR(lim, A0(k, j), 1e-4 * m) << "A" << k + 1 << j + 1;
  }
  // heave has no limit: it grows like ln(1/k₀), the same step each time k₀ halves (measured
  // 0.252 m and 0.249 m)
  const double d1 = r.added_mass[1](2, 2) - r.added_mass[2](2, 2),
               d2 = r.added_mass[0](2, 2) - r.added_mass[1](2, 2);
  EXPECT_GT(d1, 0.1 * m);
  EXPECT_NEAR(d2 / d1, 1.0, 0.05);
  // the net fluxes: heave's is the waterplane area, the others' nothing
  EXPECT_NEAR(std::abs(r.zero_frequency_flux[2]), r.zero_frequency_flux.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT(r.zero_frequency_flux.head<2>().cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(r.zero_frequency_flux.tail<3>().cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
