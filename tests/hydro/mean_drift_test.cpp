// ctest-labels: unit physics
// Mean drift forces (hydro/mean_drift.h), the fast checks: port/starboard symmetry in head seas,
// the WAMIT .8/.9 export's normalisation, the error without kept potentials. The comparisons
// with analytic results and far vs near field are in mean_drift_slow_test.cpp (label slow).
#include "hydro/mean_drift.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "buoyancy/hull_generators.h"
#include "config/hull_json.h"
#include "config/hydrodb/wamit.h"
#include "core/error.h"
#include "hydro/panel_method.h"

namespace {

using namespace seaway;
using namespace seaway::hydro;
using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1025.0, kG = 9.81;

// A box whose mesh is exactly port/starboard symmetric (the y > 0 half of make_box mirrored),
// fixed and in head seas: the sway force and yaw moment vanish by symmetry, far and near field.
// No lid (the lid mesher's rings are not mirror-symmetric); KB = 2 is below the first irregular
// frequency of this box (ω 5.9 rad/s, docs/physics.md "Irregular frequencies").
TEST(MeanDrift, SymmetricBodyInHeadSeasHasNoSwayOrYawDrift) {
  buoyancy::BoxParams p;
  p.length_m = 1.0;
  p.beam_m = 2.0;
  p.depth_m = 1.5;
  p.nx = 4;
  p.ny = 8;
  p.nz = 6;
  const buoyancy::TriMesh box = buoyancy::make_box(p);
  buoyancy::TriMesh m;
  m.vertices = box.vertices;
  for (auto& v : m.vertices) v.z() -= 1.0;  // draft 1 m
  const std::size_t nv = m.vertices.size();
  for (std::size_t i = 0; i < nv; ++i)
    m.vertices.push_back({m.vertices[i].x(), -m.vertices[i].y(), m.vertices[i].z()});
  for (const auto& t : box.triangles) {
    const double yc = (box.vertices[t[0]].y() + box.vertices[t[1]].y() + box.vertices[t[2]].y());
    if (yc <= 0) continue;
    m.triangles.push_back(t);
    // mirrored, with the order reversed so the normal stays outward
    m.triangles.push_back(
        {std::uint32_t(t[0] + nv), std::uint32_t(t[2] + nv), std::uint32_t(t[1] + nv)});
  }
  PanelMethodOptions o;
  o.keep_potentials = true;
  o.lid = false;
  o.zero_frequency = o.infinite_frequency = false;
  o.omegas_rad_s = {std::sqrt(2.0 / p.beam_m * kG)};
  o.headings_rad = {kPi};
  const PanelResult r = solve_panel_method(m, Eigen::Vector3d::Zero(), o, "box");
  const MeanDrift md = mean_drift(drift_input(r, o), MeanDriftOptions{}, "box");
  const Vector6d& F = md.fixed.far_field[0][0];
  const Vector6d& N = md.fixed.near_field[0][0];
  std::printf(
      "symmetric box (%zu panels), head seas: far Fx %.2f Fy %.2g Mz %.2g; near Fx %.2f Fy %.2g Mz "
      "%.2g\n",
      r.panels, F[0], F[1], F[5], N[0], N[1], N[5]);
  const double s = std::abs(F[0]);
  EXPECT_GT(s, 0.1 * 0.5 * kRho * kG * p.beam_m);  // a real drift to compare with
  EXPECT_LT(std::abs(F[1]), 1e-8 * s);
  EXPECT_LT(std::abs(F[5]), 1e-8 * s * p.beam_m);
  EXPECT_LT(std::abs(N[1]), 1e-8 * s);
  EXPECT_LT(std::abs(N[5]), 1e-8 * s * p.beam_m);
}

TEST(MeanDrift, WithoutKeptPotentialsIsAnError) {
  PanelResult r;
  PanelMethodOptions o;
  o.omegas_rad_s = {1.0};
  EXPECT_THROW(mean_drift(drift_input(r, o), MeanDriftOptions{}, "x"), Error);
}

// WAMIT .8 (momentum: modes 1, 2, 6) and _fixed.9 (pressure: 1–6): PER β β I |F̄| φ Re Im with
// F̄ = F / (ρ g A² Lᵏ), k = 1 forces, 2 moments (WAMIT User Manual v7, ch. 4).
TEST(MeanDrift, WamitDriftFilesAreNormalised) {
  Database db;
  db.method = Method::kPanelMethod;
  db.omegas_rad_s = db.excitation_omegas_rad_s = {1.0};
  db.headings_rad = {kPi};
  SpeedData sd;
  sd.added_mass = sd.damping = {Matrix6d::Identity()};
  Vector6d f;
  f << -100.0, 2.0, 30.0, 4.0, 5.0, -60.0;
  sd.drift_far_field = sd.drift_near_field = {{f}};
  sd.drift_far_field_fixed = sd.drift_near_field_fixed = {{f}};
  db.speeds = {sd};
  const auto dir = std::filesystem::temp_directory_path() / "seaway_drift_wamit";
  std::filesystem::create_directories(dir);
  const double L = 2.0;
  const auto files = config::write_wamit(db, dir / "b", L);
  // the free body's near field (with Pinkster's term V) as b.9, the fixed body's as b_fixed.9
  std::ifstream in8(dir / "b.8"), in9(dir / "b_fixed.9"), in9f(dir / "b.9");
  ASSERT_TRUE(in8.good() && in9.good() && in9f.good());
  int n8 = 0, n9 = 0, n9f = 0;
  double per, b1, b2, mod, pha, re, im;
  int i;
  while (in8 >> per >> b1 >> b2 >> i >> mod >> pha >> re >> im) {
    ++n8;
    EXPECT_TRUE(i == 1 || i == 2 || i == 6);
    EXPECT_NEAR(per, 2 * kPi, 1e-6);
    EXPECT_NEAR(b1, 180.0, 1e-9);
    EXPECT_NEAR(re, f[i - 1] / (db.density_kg_m3 * db.gravity_m_s2 * (i <= 3 ? L : L * L)),
                1e-6 * std::abs(re));
    EXPECT_NEAR(mod, std::abs(re), 1e-12);
  }
  while (in9 >> per >> b1 >> b2 >> i >> mod >> pha >> re >> im) ++n9;
  while (in9f >> per >> b1 >> b2 >> i >> mod >> pha >> re >> im) {
    ++n9f;
    EXPECT_NEAR(re, f[i - 1] / (db.density_kg_m3 * db.gravity_m_s2 * (i <= 3 ? L : L * L)),
                1e-6 * std::abs(re));
  }
  EXPECT_EQ(n8, 3);
  EXPECT_EQ(n9, 6);
  EXPECT_EQ(n9f, 6);
  std::filesystem::remove_all(dir);
}

}  // namespace
