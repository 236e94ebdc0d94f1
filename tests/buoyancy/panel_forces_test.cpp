// ctest-labels: physics
// Panel pressure forces: calm-water buoyancy ρ g ∇ through B, quasi-static response to a wave
// much longer than the body, and the heave Froude–Krylov force on a box in head waves,
// F3 = ρ g ζ B L e^{−kT} sin(kL/2)/(kL/2) (linear theory; e.g. Journée & Massie 2001 §6.3).
#include "buoyancy/panel_forces.h"

#include <gtest/gtest.h>

#include <cmath>

#include "buoyancy/hull_generators.h"
#include "buoyancy/hydrostatics.h"
#include "ocean/constants.h"
#include "ocean/sea_state.h"

namespace seaway::buoyancy {
namespace {

using ocean::kPi;

Hull box_hull(double L, double B, double D, int nx, int ny, int nz, double kg) {
  Hull h;
  h.mesh_H = make_box({L, B, D, nx, ny, nz});
  h.mass_kg = 1.0;
  h.cg_H = Eigen::Vector3d(0, 0, kg);
  h.gyradius_m = Eigen::Vector3d(0.35 * B, 0.25 * L, 0.25 * L);
  return h;
}

ocean::WaveField regular(double a, double period, double dir_deg, double depth = ocean::kDeepWater,
                         double rho = 1025.0) {
  ocean::WaveComponent c;
  c.amplitude_m = a;
  c.omega_rad_s = 2 * kPi / period;
  c.direction_rad = ocean::deg_to_rad(dir_deg);
  ocean::WaveFieldOptions o;
  o.depth_m = depth;
  o.density_kg_m3 = rho;
  return ocean::WaveField({c}, o);
}

Pose at(double x, double y, double z, double heel = 0, double trim = 0) {
  Pose p;
  p.p_WB = Eigen::Vector3d(x, y, z);
  p.R_WB = (Eigen::AngleAxisd(heel, Eigen::Vector3d::UnitX()) *
            Eigen::AngleAxisd(trim, Eigen::Vector3d::UnitY()))
               .toRotationMatrix();
  return p;
}

TEST(PanelForces, CalmWaterBuoyancyThroughB) {
  const double L = 10, B = 4, D = 3, T = 1.2, KG = 1.5;
  const Hull h = box_hull(L, B, D, 10, 4, 3, KG);
  const PanelModel m(h);
  PanelState s(m);
  const ocean::WaveField calm;
  const double rho = calm.options().density_kg_m3, g = calm.options().gravity_m_s2;
  // G at height KG above the keel, keel at −T
  const PanelResult r = evaluate_panels(m, s, calm, 0.0, at(0, 0, KG - T), {});
  EXPECT_NEAR(r.pressure.force_W.z() / (rho * g * L * B * T), 1.0, 1e-12);
  EXPECT_NEAR(r.pressure.force_W.x(), 0.0, 1e-6);
  EXPECT_NEAR(r.pressure.force_W.y(), 0.0, 1e-6);
  EXPECT_NEAR(r.pressure.torque_W.norm(), 0.0, 1e-6);
  EXPECT_NEAR(r.submerged_volume_m3, L * B * T, 1e-9);
  EXPECT_NEAR(r.wetted_area_m2, L * B + 2 * (L + B) * T, 1e-9);
}

// Heeled and trimmed Wigley hull in calm water: force ρg∇ vertical, and its moment about G
// equals (B − G) × F, with ∇ and B from the independent hydrostatics integration.
TEST(PanelForces, CalmWaterHeeledHullMatchesHydrostatics) {
  Hull h;
  h.mesh_H = make_wigley({});
  h.cg_H = Eigen::Vector3d(0.05, 0, 0.12);
  h.mass_kg = 1;
  const PanelModel m(h);
  PanelState s(m);
  const FloatingAttitude att{0.17, 0.15, -0.02};
  const Eigen::Isometry3d T = attitude_pose(att);
  Pose pose;
  pose.R_WB = T.linear();
  pose.p_WB = T * h.cg_H;
  ocean::WaveFieldOptions o;
  o.density_kg_m3 = 1000;
  const ocean::WaveField calm({}, o);
  const PanelResult r = evaluate_panels(m, s, calm, 0.0, pose, {});
  const Hydrostatics hs = compute_hydrostatics(h.mesh_H, att, 1000, 9.81, 1, h.cg_H);
  EXPECT_NEAR(r.pressure.force_W.z() / hs.force_W.z(), 1.0, 1e-10);
  EXPECT_NEAR(r.pressure.force_W.head<2>().norm(), 0.0, 1e-9 * hs.force_W.z());
  EXPECT_NEAR((r.pressure.torque_W - hs.moment_G_W).norm(), 0.0, 1e-9 * hs.force_W.z());
}

// A wave about 60× longer than the box: the body sees a slowly tilting surface, and the vertical
// force follows ρ g × (volume below the local surface) within the Smith-effect factor e^{−kT}.
TEST(PanelForces, LongWaveIsQuasiStatic) {
  const double L = 10, B = 4, D = 3, T = 1.0;
  const Hull h = box_hull(L, B, D, 20, 4, 6, 1.5);
  const PanelModel m(h);
  PanelState s(m);
  const double a = 0.2;
  const ocean::WaveField f = regular(a, 20.0, 90.0);  // ~625 m long, travelling east (+x)
  const double k = f.components()[0].k_rad_m, w = f.components()[0].omega_rad_s;
  const double rho = 1025, g = 9.81;
  for (double t : {0.0, 3.0, 7.0, 12.0}) {
    const PanelResult r = evaluate_panels(m, s, f, t, at(0, 0, 1.5 - T), {});
    const double eta0 = a * std::cos(-w * t);  // at x = 0
    // quasi-static: F = ρ g L B (T + η e^{−kT}) with kL ≪ 1 (the sinc factor ≈ 1 − (kL)²/24)
    const double expect = rho * g * L * B * (T + eta0 * std::exp(-k * T));
    EXPECT_NEAR(r.pressure.force_W.z() / expect, 1.0, 2e-3) << "t=" << t;
  }
}

// F3 for a box fixed at draft T in head waves of small amplitude ζ (linear Froude–Krylov).
TEST(PanelForces, BoxHeadSeaHeaveForceMatchesF3) {
  const double L = 20, B = 6, D = 8, T = 3, zeta = 0.01;
  const Hull h = box_hull(L, B, D, 80, 6, 8, 4.0);
  const PanelModel m(h);
  PanelState s(m);
  for (double period : {3.5, 4.5, 6.0}) {
    // head seas for a ship heading east (+x): waves travel west, compass 270°
    const ocean::WaveField f = regular(zeta, period, 270.0);
    const double k = f.components()[0].k_rad_m, w = f.components()[0].omega_rad_s;
    const double rho = 1025, g = 9.81, x = k * L / 2;
    const double F3 = rho * g * zeta * B * L * std::exp(-k * T) * std::sin(x) / x;
    double fmax = -1e300, fmin = 1e300;
    const int n = 64;
    for (int i = 0; i < n; ++i) {
      const double t = (2 * kPi / w) * i / n;
      const PanelResult r = evaluate_panels(m, s, f, t, at(0, 0, 4.0 - T), {});
      fmax = std::max(fmax, r.pressure.force_W.z());
      fmin = std::min(fmin, r.pressure.force_W.z());
    }
    EXPECT_NEAR(0.5 * (fmax - fmin) / std::abs(F3), 1.0, 0.02) << "T=" << period << " kL/2=" << x;
  }
}

// Volume and force are continuous as a body is lowered through the surface (no jumps when
// vertices and whole rows of vertices cross z = 0).
TEST(PanelForces, ForceContinuousWhileLowering) {
  const Hull h = box_hull(4, 2, 2, 4, 2, 4, 1.0);  // rows of vertices at z = 0, 0.5, 1, …
  const PanelModel m(h);
  PanelState s(m);
  const ocean::WaveField calm;
  const double rho = 1025, g = 9.81;
  double prev = 0;
  for (int i = 0; i <= 400; ++i) {
    const double draft = -0.1 + 2.2 * i / 400.0;  // from clear of the water to submerged
    const PanelResult r = evaluate_panels(m, s, calm, 0.0, at(0, 0, 1.0 - draft), {});
    const double T = std::clamp(draft, 0.0, 2.0);
    ASSERT_TRUE(r.pressure.force_W.allFinite());
    EXPECT_NEAR(r.pressure.force_W.z(), rho * g * 8 * T, 1e-6 * rho * g * 8) << draft;
    if (i > 0) {
      EXPECT_LE(std::abs(r.pressure.force_W.z() - prev), rho * g * 8 * 2.2 / 400 * 1.0001);
    }
    prev = r.pressure.force_W.z();
  }
}

TEST(PanelForces, LocalHydrostaticEqualsIncidentInCalmWater) {
  const Hull h = box_hull(10, 4, 3, 10, 4, 3, 1.5);
  const PanelModel m(h);
  PanelState s(m);
  const ocean::WaveField calm;
  PanelOptions o;
  o.pressure = PressureModel::kLocalHydrostatic;
  const PanelResult a = evaluate_panels(m, s, calm, 0.0, at(0, 0, 0.3, 0.1, 0.02), {}, o);
  const PanelResult b = evaluate_panels(m, s, calm, 0.0, at(0, 0, 0.3, 0.1, 0.02), {});
  EXPECT_NEAR((a.pressure.force_W - b.pressure.force_W).norm(), 0.0, 1e-6);
  EXPECT_NEAR((a.pressure.torque_W - b.pressure.torque_W).norm(), 0.0, 1e-5);
}

// In a short wave the local-hydrostatic model ignores the e^{kz} decay and overestimates the
// heave force amplitude; the incident model follows F3.
TEST(PanelForces, LocalHydrostaticOverestimatesShortWaveForce) {
  const double L = 20, B = 6, D = 8, T = 3;
  const Hull h = box_hull(L, B, D, 80, 6, 8, 4.0);
  const PanelModel m(h);
  PanelState s(m);
  const ocean::WaveField f = regular(0.01, 6.0, 270.0);
  PanelOptions lh;
  lh.pressure = PressureModel::kLocalHydrostatic;
  double amp_inc = 0, amp_lh = 0;
  for (int i = 0; i < 32; ++i) {
    const double t = 6.0 * i / 32;
    amp_inc = std::max(amp_inc,
                       std::abs(evaluate_panels(m, s, f, t, at(0, 0, 1), {}).pressure.force_W.z() -
                                1025 * 9.81 * L * B * T));
    amp_lh = std::max(
        amp_lh, std::abs(evaluate_panels(m, s, f, t, at(0, 0, 1), {}, lh).pressure.force_W.z() -
                         1025 * 9.81 * L * B * T));
  }
  const double k = f.components()[0].k_rad_m;
  EXPECT_NEAR(amp_lh / amp_inc, std::exp(k * T), 0.03 * std::exp(k * T));
}

TEST(PanelForces, FiniteDepthMatchesFieldPressure) {
  // vertex pressures equal WaveField::pressure (the reference scalar query) in finite depth
  const Hull h = box_hull(10, 4, 3, 10, 4, 3, 1.5);
  const PanelModel m(h);
  PanelState s(m);
  const ocean::WaveField f = regular(0.5, 7.0, 30.0, 12.0);
  PanelOptions o;
  const Pose pose = at(3, -2, -0.2, 0.05, 0.03);
  sample_waves(m, s, f, 2.5, pose, o);
  int checked = 0;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!(s.depth[i] > 0.05)) continue;
    const Eigen::Vector3d q(s.x[i], s.y[i], s.z[i]);
    EXPECT_NEAR(s.p[i], f.pressure(q, 2.5), 1e-3 * 1025 * 9.81) << i;
    EXPECT_NEAR((s.u[i] - f.velocity(q, 2.5)).norm(), 0.0, 1e-5);
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

}  // namespace
}  // namespace seaway::buoyancy

namespace seaway::buoyancy {
namespace {

// A 32-component JONSWAP sea, Hs 3 m, Tp 9 s, spread (s = 10), deep water.
ocean::WaveField spread_sea(int seed) {
  ocean::SeaStateSpec sp;
  sp.type = ocean::SeaType::kJonswap;
  sp.hs_m = 3;
  sp.tp_s = 9;
  sp.spreading_s = 10;
  sp.components = 32;
  sp.seed = std::uint64_t(seed);
  return ocean::build_wave_field(sp);
}

// The vectorised float kernel against the double-precision std:: loop, and that against the
// field's own scalar pressure/velocity queries, in a 32-component spread deep-water sea.
TEST(PanelForces, FastKinematicsMatchesDoublePrecision) {
  const ocean::WaveField f = spread_sea(3);
  double suma = 0;
  for (const auto& c : f.components()) suma += c.amplitude_m;
  const Hull h = box_hull(60, 12, 10, 40, 8, 8, 5.0);
  const PanelModel m(h);
  PanelState fast(m), slow(m);
  PanelOptions fo, so;
  so.fast_kinematics = false;
  const Pose pose = at(1234.5, -987.0, 1.0, 0.03, -0.02);
  for (double t : {0.0, 17.3, 3600.0}) {
    sample_waves(m, fast, f, t, pose, fo);
    sample_waves(m, slow, f, t, pose, so);
    const double rg = 1025 * 9.81;
    for (std::size_t i = 0; i < fast.x.size(); ++i) {
      ASSERT_NEAR(fast.p[i], slow.p[i], 2e-6 * rg * suma) << i;
      ASSERT_NEAR((fast.u[i] - slow.u[i]).norm(), 0.0, 1e-5 * suma) << i;
      if (slow.depth[i] > 0.01) {
        const Eigen::Vector3d q(slow.x[i], slow.y[i], slow.z[i]);
        ASSERT_NEAR(slow.p[i], f.pressure(q, t), 2e-6 * rg * suma) << i;
      }
    }
  }
}

}  // namespace
}  // namespace seaway::buoyancy

#include "buoyancy/damping.h"
#include "buoyancy/piece_kernel.h"
#include "core/cpu.h"

namespace seaway::buoyancy {
namespace {

// The whole-triangle kernel (buoyancy/piece_kernel.h), portable and AVX2, against the same
// sums written out per triangle with Eigen: pressure F = −an Σp/3 and M = ∫ r × (−p n) dA for
// p linear, volume −(e_z·an) Σd/3, area, and the per-panel drag of buoyancy/damping.h at the
// centroid; a moving, heeled box in a 32-component sea, with and without the steady-flow drag.
TEST(PanelForces, WholeTriangleKernelMatchesPerTriangleSums) {
  const ocean::WaveField f = spread_sea(5);
  Hull h = box_hull(60, 12, 10, 40, 8, 8, 5.0);
  h.drag.linear_pressure_pa_s_m = 30.0;
  for (bool steady : {false, true}) {
    PanelModel m(h);
    m.steady_pressure_drag = steady;
    PanelState s(m);
    const Pose pose = at(10.0, 5.0, 1.0, 0.05, -0.03);
    Twist tw;
    tw.v_WB = Eigen::Vector3d(4.0, 0.7, -0.3);
    tw.w_WB = Eigen::Vector3d(0.05, -0.02, 0.03);
    sample_waves(m, s, f, 12.0, pose, {});
    clip_panels(m, s);
    const double rho = 1025.0;
    const Eigen::Matrix3d Rt = pose.R_WB.transpose();
    const Eigen::Vector3d ez = pose.R_WB.row(2).transpose(), v_B = Rt * tw.v_WB, w_B = Rt * tw.w_WB;
    const double cf = ittc57_friction_coefficient(tw.v_WB.norm() * m.waterline_length_m /
                                                  h.drag.kinematic_viscosity_m2_s);
    Eigen::Vector3d Fp = Eigen::Vector3d::Zero(), Mp = Fp, Fd = Fp, Md = Fp, Ff = Fp, Mf = Fp;
    double area = 0, volume = 0, scale_f = 0, scale_d = 0;
    std::size_t whole = 0;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const auto& tr = m.triangles[t];
      if (!(s.depth[tr[0]] > 0 && s.depth[tr[1]] > 0 && s.depth[tr[2]] > 0)) continue;
      ++whole;
      const Eigen::Vector3d& an = m.area_normal_B[t];
      double sp3 = 0, sd = 0;
      Eigen::Vector3d S = Eigen::Vector3d::Zero(), us = Eigen::Vector3d::Zero();
      for (int v = 0; v < 3; ++v) {
        sp3 += s.p[tr[v]];
        sd += s.depth[tr[v]];
        us += s.u_B[tr[v]];
      }
      for (int v = 0; v < 3; ++v) S += (sp3 + s.p[tr[v]]) * m.vertices_B[tr[v]] / 12.0;
      Fp -= an * sp3 / 3.0;
      Mp -= S.cross(an);
      area += m.area_m2[t];
      volume -= ez.dot(an) * sd / 3.0;
      scale_f += an.norm() * sp3;
      const Eigen::Vector3d& rc = m.centroid_B[t];
      const Eigen::Vector3d vrel = v_B + w_B.cross(rc) - us / 3.0;
      Eigen::Vector3d fp, ff;
      panel_drag(h.drag, rho, cf, m.area_m2[t], m.normal_B[t], vrel, fp, ff);
      if (steady)
        fp = panel_pressure_drag(h.drag, rho, m.area_m2[t], m.normal_B[t],
                                 v_B.x() * m.normal_B[t].x());
      Fd += fp;
      Md += rc.cross(fp);
      Ff += ff;
      Mf += rc.cross(ff);
      scale_d += fp.norm() + ff.norm();
    }
    ASSERT_GT(whole, 200u);
    ASSERT_LT(whole, m.triangles.size());
    EXPECT_EQ(s.n_whole, whole);
    EXPECT_GT(s.n_clipped, 20u);

    detail::WholeTriangles in;
    in.n = in.stride = m.triangle_stride;
    in.geometry = m.triangle_rows.data();
    in.state = s.triangle_state.data();
    for (int c = 0; c < 3; ++c) {
      in.ez[c] = ez[c];
      in.v[c] = v_B[c];
      in.w[c] = w_B[c];
    }
    in.with_drag = true;
    in.steady_pressure_drag = steady;
    in.linear = h.drag.linear_pressure_pa_s_m;
    in.half_rho_cd_pressure = 0.5 * rho * h.drag.cd_pressure;
    in.half_rho_cd_suction = 0.5 * rho * h.drag.cd_suction;
    in.friction = 0.5 * rho * cf * (1.0 + h.drag.form_factor);
    auto v3 = [](const double* d) { return Eigen::Vector3d(d[0], d[1], d[2]); };
    const double L = 30.0;  // moment arm scale [m]
    auto check = [&](const detail::WholeTriangleSums& r, const char* which) {
      SCOPED_TRACE(std::string(which) + (steady ? ", steady drag" : ", full drag"));
      EXPECT_LT((v3(r.pressure_force) - Fp).norm(), 1e-12 * scale_f);
      EXPECT_LT((v3(r.pressure_moment) - Mp).norm(), 1e-12 * scale_f * L);
      EXPECT_LT((v3(r.drag_force) - Fd).norm(), 1e-12 * scale_d);
      EXPECT_LT((v3(r.drag_moment) - Md).norm(), 1e-12 * scale_d * L);
      EXPECT_LT((v3(r.friction_force) - Ff).norm(), 1e-12 * scale_d);
      EXPECT_LT((v3(r.friction_moment) - Mf).norm(), 1e-12 * scale_d * L);
      EXPECT_NEAR(r.area, area, 1e-12 * area);
      EXPECT_NEAR(r.volume, volume, 1e-12 * area * 10.0);
    };
    detail::WholeTriangleSums portable;
    detail::integrate_whole_portable(in, portable);
    check(portable, "portable");
    if (core::cpu_has_avx2_fma()) {
      detail::WholeTriangleSums avx2;
      detail::integrate_whole_avx2(in, avx2);
      check(avx2, "avx2");
    }
  }
}

}  // namespace
}  // namespace seaway::buoyancy
