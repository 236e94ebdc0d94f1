// ctest-labels: unit physics
// The hydrostatic part of the near-field mean drift (hydro/mean_drift.h: the waterline term I
// with the relative elevation −X₃, term IV α × W⁽¹⁾ and Pinkster's term V of the second-order
// rotation) against the exact mean hydrostatic wrench, obtained geometrically: a body moved
// quasi-statically (ω → 0, so the hydrodynamic pressures vanish: zero potentials, no incident
// wave) through real or complex motion amplitudes, its mesh moved rigidly (R = e^{[α(t)×]}, the
// rotation vector of hydro/mean_drift.h) at N phases of a cycle, clipped at z = 0 by seaway's
// clipping (buoyancy/clipping.h), ρ g z n and ρ g z (x − G(t)) × n integrated exactly over the
// wetted pieces (edge-midpoint rule, exact for the quadratic integrand on a flat triangle),
// averaged, the static wrench subtracted; the second-order coefficient from two amplitudes by
// Richardson extrapolation (the mean is c₂ s² + c₄ s⁴ + …, and the ratio of the two means shows
// the s² scaling). Term IV's first-order wrench −C ξ takes C from central differences of the
// same exact wrench, so nothing of the drift code's geometry enters the reference.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "buoyancy/clipping.h"
#include "buoyancy/hull_generators.h"
#include "buoyancy/mesh.h"
#include "hydro/mean_drift.h"

namespace {

using namespace seaway;
using namespace seaway::hydro;
using cd = std::complex<double>;
using V3 = Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1025.0, kG = 9.81;

// The exact hydrostatic wrench on the part of the mesh below z = 0, the mesh moved by the
// translation xi and the rotation vector al about G0: F = ρg ∫ z n dS, M = ρg ∫ z (x − G(t)) × n
// dS with G(t) = G0 + xi (n out of the hull: −p n with p = −ρ g z), world axes.
Vector6d exact_wrench(const buoyancy::TriMesh& m, const V3& G0, const V3& xi, const V3& al) {
  const double a = al.norm();
  const Eigen::Matrix3d R =
      a > 0 ? Eigen::AngleAxisd(a, al / a).toRotationMatrix() : Eigen::Matrix3d::Identity();
  const V3 Gt = G0 + xi;
  std::vector<V3> x(m.vertices.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = Gt + R * (m.vertices[i] - G0);
  Vector6d W = Vector6d::Zero();
  for (const auto& t : m.triangles) {
    const std::array<V3, 3> v{x[t[0]], x[t[1]], x[t[2]]};
    std::array<buoyancy::ClipTriangle, 2> pieces;
    const int np = buoyancy::clip_triangle({-v[0].z(), -v[1].z(), -v[2].z()}, pieces);
    for (int k = 0; k < np; ++k) {
      std::array<V3, 3> q;
      for (int j = 0; j < 3; ++j) {
        const auto& w = pieces[k][j].w;
        q[j] = w[0] * v[0] + w[1] * v[1] + w[2] * v[2];
      }
      const V3 cr = 0.5 * (q[1] - q[0]).cross(q[2] - q[0]);  // n dS
      for (int j = 0; j < 3; ++j) {
        const V3 p = 0.5 * (q[j] + q[(j + 1) % 3]);
        const V3 f = kRho * kG * p.z() * cr / 3.0;
        W.head<3>() += f;
        W.tail<3>() += (p - Gt).cross(f);
      }
    }
  }
  return W;
}

struct Motion {
  Vector6c xi;  // per unit scale: surge, sway, heave [m], roll, pitch, yaw [rad]
};

// the mean of the exact wrench over nph phases of Re{s ξ e^{iθ}} minus the static wrench
Vector6d exact_mean(const buoyancy::TriMesh& m, const V3& G0, const Vector6c& xi, double s,
                    int nph) {
  Vector6d sum = Vector6d::Zero();
  for (int k = 0; k < nph; ++k) {
    const cd e = std::exp(cd(0.0, 2.0 * kPi * k / nph));
    Vector6d q;
    for (int j = 0; j < 6; ++j) q[j] = s * (xi[j] * e).real();
    sum += exact_wrench(m, G0, q.head<3>(), q.tail<3>());
  }
  return sum / nph - exact_wrench(m, G0, V3::Zero(), V3::Zero());
}

// C = −∂W/∂q about rest by central differences (error ∝ δ²)
Matrix6d exact_stiffness(const buoyancy::TriMesh& m, const V3& G0) {
  Matrix6d C;
  const double d = 1e-5;
  for (int j = 0; j < 6; ++j) {
    Vector6d q = Vector6d::Zero();
    q[j] = d;
    const Vector6d wp = exact_wrench(m, G0, q.head<3>(), q.tail<3>());
    const Vector6d wm = exact_wrench(m, G0, -q.head<3>(), -q.tail<3>());
    C.col(j) = -(wp - wm) / (2 * d);
  }
  return C;
}

// the wetted panels at rest, as the panel method hands them to the drift (z = 0 exactly on
// the waterline)
std::vector<std::array<V3, 3>> wetted(const buoyancy::TriMesh& m) {
  std::vector<std::array<V3, 3>> out;
  for (const auto& t : m.triangles) {
    const std::array<V3, 3> v{m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]};
    std::array<buoyancy::ClipTriangle, 2> pieces;
    const int np = buoyancy::clip_triangle({-v[0].z(), -v[1].z(), -v[2].z()}, pieces);
    for (int k = 0; k < np; ++k) {
      std::array<V3, 3> q;
      for (int j = 0; j < 3; ++j) {
        const auto& w = pieces[k][j].w;
        q[j] = w[0] * v[0] + w[1] * v[1] + w[2] * v[2];
        if (pieces[k][j].on_surface) q[j].z() = 0.0;
      }
      if ((q[1] - q[0]).cross(q[2] - q[0]).norm() < 1e-12) continue;
      out.push_back(q);
    }
  }
  return out;
}

// the near field's hydrostatic terms for the prescribed motion xi (zero potentials, no wave,
// ω small), with or without term V
Vector6d near_field(const buoyancy::TriMesh& m, const V3& G0, const Matrix6d& C, const Vector6c& xi,
                    bool term_v) {
  DriftInput in;
  in.panel_vertices = wetted(m);
  in.ref_W = G0;
  in.omegas_rad_s = {1e-4};
  in.headings_rad = {kPi};
  in.density_kg_m3 = kRho;
  in.gravity_m_s2 = kG;
  in.body_potentials = {Eigen::MatrixXcd::Zero(Eigen::Index(in.panel_vertices.size()), 7)};
  MeanDriftOptions d;
  d.has_mass = true;
  d.stiffness = C;
  d.prescribed_motions = {{xi}};
  d.incident_wave = false;
  d.second_order_rotation = term_v;
  return mean_drift(in, d, "test").free.near_field[0][0];
}

struct Case {
  std::string name;
  buoyancy::TriMesh mesh;
  V3 G0;
  Vector6c xi;
  double scale;   // amplitude s: the motion is s ξ
  double length;  // body size for the moments' scale [m]
};

// Box barge 30 × 10 × 4 m at 2 m draft, G 1 m above the waterplane (so the waterline term has
// roll and pitch moments), heave, roll, pitch and yaw with different phases.
Case box_case() {
  buoyancy::BoxParams p;
  p.length_m = 30.0;
  p.beam_m = 10.0;
  p.depth_m = 4.0;
  p.nx = 30;
  p.ny = 10;
  p.nz = 4;
  Case c{"box 30x10, G 1 m above the waterplane",
         buoyancy::make_box(p),
         V3(0.0, 0.0, 1.0),
         {},
         0.2,
         30.0};
  buoyancy::transform_mesh(c.mesh, 1.0, V3(0, 0, -2.0));
  c.xi << 0.0, 0.0, cd(0.5, 0.0), cd(0.1, 0.0), cd(0.0, 0.03), cd(0.02, 0.01);
  return c;
}

// Vertical cylinder R 2 m, draft 3 m, its axis at (3, −1.5): the reference point (the origin,
// 0.5 m below the waterplane) is not above its centre of buoyancy (M⁽⁰⁾ ≠ 0), so the
// waterplane's first moments, the −Q M⁽⁰⁾ term and r_B × Q ẑ all enter.
Case cylinder_case() {
  buoyancy::CylinderParams p;
  p.radius_m = 2.0;
  p.height_m = 5.0;
  p.segments = 48;
  p.levels = 5;
  p.rings = 3;
  Case c{"cylinder R 2 at (3, -1.5), G 0.5 m below the waterplane",
         buoyancy::make_cylinder(p),
         V3(0.0, 0.0, -0.5),
         {},
         0.2,
         5.0};
  buoyancy::transform_mesh(c.mesh, 1.0, V3(3.0, -1.5, -3.0));
  c.xi << 0.0, 0.0, cd(0.3, 0.2), cd(0.0, 0.08), cd(0.06, 0.0), cd(0.0, 0.0);
  return c;
}

// Sphere R 2 m (64 × 32 facets) with the waterline 0.674 m above its centre, in the middle of
// a band of facets (polar angle 109.69°, the band 106.875–112.5°, 0.185 m high): a tumblehome
// waterline (n_z ≠ 0), so the waterline term has a vertical force; G off the centre. The
// amplitudes keep the waterline inside that band (|X₃| ≤ 0.04 m): where it crosses a ring of
// vertices the exact wrench of the faceted body has kinks and is no longer c₂ s² + c₄ s⁴.
Case sphere_case() {
  buoyancy::SphereParams p;
  p.radius_m = 2.0;
  p.segments = 64;
  p.rings = 32;
  const double zc = -2.0 * std::cos(kPi * (19.5 / 32.0));  // waterline above the centre
  Case c{"sphere R 2, waterline mid-band, G off centre",
         buoyancy::make_sphere(p),
         V3(0.2, 0.1, -0.3),
         {},
         0.05,
         4.0};
  buoyancy::transform_mesh(c.mesh, 1.0, V3(0, 0, -2.0 - zc));
  c.xi << 0.0, 0.0, cd(0.4, 0.0), cd(0.05, 0.05), cd(0.0, 0.07), cd(0.0, 0.0);
  return c;
}

TEST(MeanDriftHydrostatic, NearFieldTermsMatchTheExactMeanHydrostaticWrench) {
  const int nph = 64;
  for (const Case& c : {box_case(), cylinder_case(), sphere_case()}) {
    const Matrix6d C = exact_stiffness(c.mesh, c.G0);
    const double s = c.scale;
    const Vector6d m1 = exact_mean(c.mesh, c.G0, c.xi, s, nph);
    const Vector6d m2 = exact_mean(c.mesh, c.G0, c.xi, 0.5 * s, nph);
    // m(s) = c₂ s² + c₄ s⁴: Richardson on s and s/2
    const Vector6d c1 = m1 / (s * s), c2 = m2 / (0.25 * s * s);
    const Vector6d ex = (4.0 * c2 - c1) / 3.0;
    const Vector6d nf = near_field(c.mesh, c.G0, C, c.xi, true);
    const Vector6d nf0 = near_field(c.mesh, c.G0, C, c.xi, false);
    // scale: the largest force coefficient and moment coefficient of the exact answer
    const double sf = ex.head<3>().cwiseAbs().maxCoeff(), sm = ex.tail<3>().cwiseAbs().maxCoeff();
    std::printf("%s:\n", c.name.c_str());
    for (int i = 0; i < 6; ++i) {
      std::printf(
          "  mode %d: exact %.6g (amplitudes s, s/2: %.6g, %.6g; m(s)/m(s/2) %.4f)  near field "
          "%.6g (%+.2e of the mode's scale)  without term V %.6g\n",
          i + 1, ex[i], c1[i], c2[i], m2[i] != 0 ? m1[i] / m2[i] : 0.0, nf[i],
          (nf[i] - ex[i]) / (i < 3 ? sf : sm), nf0[i]);
    }
    for (int i = 0; i < 6; ++i) {
      const double scale = i < 3 ? sf : sm;
      // the mean scales as the amplitude squared (the ratio of the two means ≈ 4)
      if (std::abs(ex[i]) > 0.05 * scale) {
        EXPECT_NEAR(m1[i] / m2[i], 4.0, 0.02) << c.name << " mode " << i + 1;
      }
      // the near field's three hydrostatic terms give the exact mean, all six components:
      // measured within 7e-8 of the mode's scale on the box and the cylinder (what is left of
      // the Richardson step and the differenced C; the vertical walls give the waterline term
      // no vertical part), 3.7e-4 on the sphere, whose tumblehome waterline term has the
      // midpoint rule's error on its 64 chords, (ΔX₃)²/12 per chord; the horizontal components
      // are 0 exactly (the buoyancy is vertical) and the terms I and IV cancel there
      EXPECT_NEAR(nf[i], ex[i], 2e-3 * scale) << c.name << " mode " << i + 1;
    }
    // without term V the near field misses the exact mean by far more than that
    double worst = 0.0;
    for (int i = 2; i <= 4; ++i)
      worst = std::max(worst, std::abs(nf0[i] - ex[i]) / (i < 3 ? sf : sm));
    EXPECT_GT(worst, 10 * 2e-3) << c.name;
  }
}

}  // namespace
