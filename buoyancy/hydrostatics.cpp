#include "buoyancy/hydrostatics.h"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "buoyancy/clipping.h"
#include "core/error.h"

namespace seaway::buoyancy {

using V3 = Eigen::Vector3d;

Eigen::Isometry3d attitude_pose(const FloatingAttitude& a) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      (Eigen::AngleAxisd(a.heel_rad, V3::UnitX()) * Eigen::AngleAxisd(a.trim_rad, V3::UnitY()))
          .toRotationMatrix();
  T.translation() = V3(0.0, 0.0, -a.draft_m);
  return T;
}

namespace {

// Surface integrals over the wetted part, world frame, origin at o (a world point on z = 0).
struct Integrals {
  double vol = 0, vx = 0, vy = 0, vz = 0;  // ∫ z n_z, ∫ x z n_z, ∫ y z n_z, ∫ ½z² n_z
  double a = 0, ax = 0, ay = 0, axx = 0, ayy = 0, axy = 0;  // −∫ f n_z over wet = ∫_wp f
  double wet = 0;
};

template <bool kFull>
Integrals integrate(const TriMesh& m, const Eigen::Isometry3d& T, const V3& o) {
  Integrals I;
  std::array<ClipTriangle, 2> pieces;
  for (const auto& t : m.triangles) {
    const V3 p[3] = {T * m.vertices[t[0]] - o, T * m.vertices[t[1]] - o, T * m.vertices[t[2]] - o};
    const std::array<double, 3> d = {-p[0].z(), -p[1].z(), -p[2].z()};
    const int n = clip_triangle(d, pieces);
    for (int k = 0; k < n; ++k) {
      V3 q[3];
      for (int v = 0; v < 3; ++v) {
        const auto& w = pieces[k][v].w;
        q[v] = w[0] * p[0] + w[1] * p[1] + w[2] * p[2];
        if (pieces[k][v].on_surface) q[v].z() = 0.0;
      }
      const V3 an = 0.5 * (q[1] - q[0]).cross(q[2] - q[0]);  // area × outward normal
      const double nz = an.z();
      // edge midpoints: exact for quadratics over a triangle, weights A/3
      const V3 m0 = 0.5 * (q[0] + q[1]), m1 = 0.5 * (q[1] + q[2]), m2 = 0.5 * (q[2] + q[0]);
      auto quad = [&](auto f) { return (f(m0) + f(m1) + f(m2)) / 3.0; };
      I.vol += nz * quad([](const V3& r) { return r.z(); });
      if constexpr (kFull) {
        I.vx += nz * quad([](const V3& r) { return r.x() * r.z(); });
        I.vy += nz * quad([](const V3& r) { return r.y() * r.z(); });
        I.vz += nz * quad([](const V3& r) { return 0.5 * r.z() * r.z(); });
        I.a -= nz;
        I.ax -= nz * quad([](const V3& r) { return r.x(); });
        I.ay -= nz * quad([](const V3& r) { return r.y(); });
        I.axx -= nz * quad([](const V3& r) { return r.x() * r.x(); });
        I.ayy -= nz * quad([](const V3& r) { return r.y() * r.y(); });
        I.axy -= nz * quad([](const V3& r) { return r.x() * r.y(); });
        I.wet += an.norm();
      }
    }
  }
  return I;
}

}  // namespace

double displaced_volume(const TriMesh& mesh_H, const FloatingAttitude& att) {
  return integrate<false>(mesh_H, attitude_pose(att), V3::Zero()).vol;
}

Hydrostatics compute_hydrostatics(const TriMesh& mesh_H, const FloatingAttitude& att, double rho,
                                  double g, double mass_kg, const V3& cg_H) {
  Hydrostatics h;
  h.attitude = att;
  h.rho_kg_m3 = rho;
  h.g_m_s2 = g;
  const Eigen::Isometry3d T = attitude_pose(att);
  const V3 G_W = T * cg_H;
  // integrate about the point on the surface above G (keeps the sums well-conditioned)
  const V3 o(G_W.x(), G_W.y(), 0.0);
  const Integrals I = integrate<true>(mesh_H, T, o);
  h.volume_m3 = I.vol;
  h.displacement_kg = rho * I.vol;
  h.wetted_area_m2 = I.wet;
  h.waterplane_area_m2 = I.a;
  h.kg_m = cg_H.z();
  const V3 g_rel = G_W - o;  // (0, 0, z_G)
  if (I.vol > 0.0) {
    const V3 cb_rel(I.vx / I.vol, I.vy / I.vol, I.vz / I.vol);
    h.cb_H = T.inverse() * (cb_rel + o);
    h.kb_m = h.cb_H.z();
    const V3 b = cb_rel - g_rel;  // B relative to G, world axes
    h.force_W = V3(0.0, 0.0, rho * g * I.vol);
    h.moment_G_W = b.cross(h.force_W);  // the weight acts at G: no moment about G
    // waterplane
    if (I.a > 0.0) {
      const double xf = I.ax / I.a, yf = I.ay / I.a;
      h.cf_H = T.inverse() * V3(xf + o.x(), yf + o.y(), 0.0);
      h.i_t_m4 = I.ayy - I.a * yf * yf;  // parallel-axis theorem
      h.i_l_m4 = I.axx - I.a * xf * xf;
      h.bm_t_m = h.i_t_m4 / I.vol;
      h.bm_l_m = h.i_l_m4 / I.vol;
    }
    auto& C = h.stiffness;
    const double rg = rho * g;
    const double zb = b.z();
    C(2, 2) = rg * I.a;
    C(2, 3) = C(3, 2) = rg * I.ay;
    C(2, 4) = C(4, 2) = -rg * I.ax;
    C(3, 3) = rg * (I.ayy + I.vol * zb);
    C(3, 4) = C(4, 3) = -rg * I.axy;
    C(3, 5) = -rg * I.vol * b.x();
    C(4, 4) = rg * (I.axx + I.vol * zb);
    C(4, 5) = -rg * I.vol * b.y();
    h.gm_t_m = C(3, 3) / (rg * I.vol);
    h.gm_l_m = C(4, 4) / (rg * I.vol);
  }
  (void)mass_kg;
  return h;
}

Equilibrium solve_equilibrium(const TriMesh& mesh_H, double mass_kg, const V3& cg_H, double rho,
                              double g, const EquilibriumOptions& opts,
                              const FloatingAttitude& att0) {
  SEAWAY_CHECK(mass_kg > 0.0 && rho > 0.0 && g > 0.0, "equilibrium inputs");
  const VolumeProps vp = volume_props(mesh_H);
  const double V = mass_kg / rho;
  const double Lx = std::max(vp.max_m.x() - vp.min_m.x(), 1e-9);
  const double By = std::max(vp.max_m.y() - vp.min_m.y(), 1e-9);
  if (V > vp.volume_m3 * (1.0 - 1e-9)) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "mass %.6g kg exceeds the displacement of the whole hull (%.6g kg at density "
                  "%.6g kg/m3): it sinks",
                  mass_kg, rho * vp.volume_m3, rho);
    throw Error(buf);
  }
  // 1. draft by bisection at the initial heel and trim (volume is monotonic in draft)
  FloatingAttitude a = att0;
  double immersion_m = 0.0;  // draft above the lowest point: scales the draft's FD step
  {
    // draft range: the hull's vertical extent in the world at this heel and trim
    double lo = 1e300, hi = -1e300;
    FloatingAttitude z0 = a;
    z0.draft_m = 0.0;
    const Eigen::Isometry3d T = attitude_pose(z0);
    for (const auto& v : mesh_H.vertices) {
      const double z = (T * v).z();
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
    double dlo = lo, dhi = hi;  // draft = −(world z of the origin) puts z = 0 between
    for (int i = 0; i < 200 && dhi - dlo > 1e-13 * (hi - lo); ++i) {
      a.draft_m = 0.5 * (dlo + dhi);
      (displaced_volume(mesh_H, a) < V ? dlo : dhi) = a.draft_m;
    }
    a.draft_m = 0.5 * (dlo + dhi);
    immersion_m = a.draft_m - lo;
  }
  // 2. Newton on (draft, heel, trim) with a central-difference Jacobian
  auto residual = [&](const FloatingAttitude& at) {
    const Hydrostatics h = compute_hydrostatics(mesh_H, at, rho, g, mass_kg, cg_H);
    const double w = rho * g * V;
    return Eigen::Vector3d((h.volume_m3 - V) / V, h.moment_G_W.x() / (w * By),
                           h.moment_G_W.y() / (w * Lx));
  };
  std::vector<int> free = {0};
  if (opts.free_heel) free.push_back(1);
  if (opts.free_trim) free.push_back(2);
  auto get = [](const FloatingAttitude& at, int i) {
    return i == 0 ? at.draft_m : (i == 1 ? at.heel_rad : at.trim_rad);
  };
  auto set = [](FloatingAttitude& at, int i, double v) {
    (i == 0 ? at.draft_m : (i == 1 ? at.heel_rad : at.trim_rad)) = v;
  };
  Equilibrium eq;
  Eigen::Vector3d r = residual(a);
  auto norm = [&](const Eigen::Vector3d& v) {
    double n = 0;
    for (int i : free) n = std::max(n, std::abs(v[i]));
    return n;
  };
  const std::size_t nf = free.size();
  int it = 0;
  for (; it < opts.max_iterations && norm(r) > opts.tolerance; ++it) {
    Eigen::MatrixXd J(nf, nf);
    Eigen::VectorXd rf(nf);
    for (std::size_t c = 0; c < nf; ++c) {
      const int i = free[c];
      // steps small against the immersion, so a shallow draft is not stepped out of the water
      const double hstep =
          i == 0 ? 1e-6 * std::min(vp.max_m.z() - vp.min_m.z(), std::max(immersion_m, 1e-9)) : 1e-6;
      FloatingAttitude ap = a, am = a;
      set(ap, i, get(a, i) + hstep);
      set(am, i, get(a, i) - hstep);
      const Eigen::Vector3d d = (residual(ap) - residual(am)) / (2 * hstep);
      for (std::size_t rr = 0; rr < nf; ++rr) J(rr, c) = d[free[rr]];
    }
    for (std::size_t rr = 0; rr < nf; ++rr) rf[rr] = r[free[rr]];
    Eigen::VectorXd dx = J.colPivHouseholderQr().solve(-rf);
    if (!dx.allFinite()) break;
    // limit angle steps to 0.2 rad, then backtrack until the residual decreases
    double scale = 1.0;
    for (std::size_t c = 0; c < nf; ++c)
      if (free[c] != 0 && std::abs(dx[c]) > 0.2) scale = std::min(scale, 0.2 / std::abs(dx[c]));
    dx *= scale;
    bool improved = false;
    for (int ls = 0; ls < 30; ++ls) {
      FloatingAttitude an = a;
      for (std::size_t c = 0; c < nf; ++c) set(an, free[c], get(a, free[c]) + dx[c]);
      const Eigen::Vector3d rn = residual(an);
      if (norm(rn) < norm(r)) {
        a = an;
        r = rn;
        improved = true;
        break;
      }
      dx *= 0.5;
    }
    if (!improved) break;
  }
  eq.iterations = it;
  eq.residual = norm(r);
  if (!(eq.residual < std::max(1e-6, opts.tolerance))) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "equilibrium not found (residual %.3g after %d iterations)",
                  eq.residual, it);
    throw Error(buf);
  }
  eq.hydrostatics = compute_hydrostatics(mesh_H, a, rho, g, mass_kg, cg_H);
  return eq;
}

}  // namespace seaway::buoyancy
