#include "buoyancy/panel_forces.h"

#include <algorithm>
#include <cmath>

#include "buoyancy/damping.h"
#include "core/error.h"

namespace seaway::buoyancy {

using V3 = Eigen::Vector3d;

PanelModel::PanelModel(const Hull& h) : hull(&h) {
  const TriMesh m = h.mesh_B();
  vertices_B = m.vertices;
  triangles = m.triangles;
  for (const auto& t : triangles) {
    const V3 an =
        0.5 * (vertices_B[t[1]] - vertices_B[t[0]]).cross(vertices_B[t[2]] - vertices_B[t[0]]);
    area_normal_B.push_back(an);
    area_m2.push_back(an.norm());
    normal_B.push_back(an.norm() > 0.0 ? V3(an / an.norm()) : V3::Zero());
    centroid_B.push_back((vertices_B[t[0]] + vertices_B[t[1]] + vertices_B[t[2]]) / 3.0);
  }
  waterline_length_m = std::max(h.extent_m().x(), 1e-3);
}

PanelState::PanelState(const PanelModel& m) {
  const std::size_t nv = m.vertices_B.size();
  for (auto* v : {&x, &y, &z, &eta, &depth, &p, &qx, &qy, &qz, &qeta, &qp, &qu, &qv, &qw})
    v->resize(nv);
  u.resize(nv);
  u_B.resize(nv);
  r_W.resize(nv);
  wet.resize(nv);
  maybe.resize(nv);
  order.resize(nv);
  pieces.resize(2 * m.triangles.size());
  clipped.resize(2 * m.triangles.size());
}

void sample_waves(const PanelModel& m, PanelState& s, const ocean::WaveField& field, double t,
                  const Pose& pose, const PanelOptions& opts) {
  s.field = &field;
  s.integrals_fresh = false;
  const std::size_t nv = m.vertices_B.size();
  for (std::size_t i = 0; i < nv; ++i) {
    s.r_W[i] = pose.R_WB * m.vertices_B[i];
    const V3 w = s.r_W[i] + pose.p_WB;
    s.x[i] = w.x();
    s.y[i] = w.y();
    s.z[i] = w.z();
  }
  const double rho = field.options().density_kg_m3, g = field.options().gravity_m_s2;
  const bool incident = opts.pressure == PressureModel::kIncident;
  const bool need_u = opts.panel_drag;
  const bool sub = incident || need_u;
  // A vertex can be wet only if one of its triangles reaches below the highest crest: η ≤ r Σa
  // (padded for the float kernel's rounding). Those vertices get η, pressure and velocity in
  // the one query, the others η only; the query's points are ordered "can be wet" first.
  std::size_t nm = 0;
  if (sub) {
    const double cap = field.ramp(t) * field.max_crest_m() * (1.0 + 1e-4) + 1e-6;
    std::fill(s.maybe.begin(), s.maybe.end(), std::uint8_t{0});
    for (const auto& tr : m.triangles)
      if (std::min({s.z[tr[0]], s.z[tr[1]], s.z[tr[2]]}) < cap)
        s.maybe[tr[0]] = s.maybe[tr[1]] = s.maybe[tr[2]] = 1;
    for (std::size_t i = 0; i < nv; ++i)
      if (s.maybe[i]) s.order[nm++] = std::uint32_t(i);
    std::size_t k = nm;
    for (std::size_t i = 0; i < nv; ++i)
      if (!s.maybe[i]) s.order[k++] = std::uint32_t(i);
  } else {
    for (std::size_t i = 0; i < nv; ++i) s.order[i] = std::uint32_t(i);
  }
  for (std::size_t j = 0; j < nv; ++j) {
    const std::uint32_t i = s.order[j];
    s.qx[j] = s.x[i];
    s.qy[j] = s.y[i];
    s.qz[j] = s.z[i];
  }
  ocean::BatchOptions bo;
  bo.parallel = false;
  bo.simd = opts.fast_kinematics;
  ocean::KinematicsBatch q;
  q.x = s.qx.data();
  q.y = s.qy.data();
  q.z = s.qz.data();
  q.eta = s.qeta.data();
  if (nm > 0) {  // the vertices that can be wet: η, p, u in one pass
    q.n = nm;
    if (incident) q.p = s.qp.data();
    if (need_u) {
      q.u = s.qu.data();
      q.v = s.qv.data();
      q.w = s.qw.data();
    }
    field.kinematics(q, t, bo);
  }
  if (nm < nv) {  // the rest: η only
    ocean::KinematicsBatch r;
    r.n = nv - nm;
    r.x = q.x + nm;
    r.y = q.y + nm;
    r.eta = q.eta + nm;
    field.kinematics(r, t, bo);
  }
  for (std::size_t j = 0; j < nv; ++j) {
    const std::uint32_t i = s.order[j];
    s.eta[i] = s.qeta[j];
    s.depth[i] = s.eta[i] - s.z[i];
    s.wet[i] = 0;
  }
  for (const auto& tr : m.triangles) {
    if (s.depth[tr[0]] > 0.0 || s.depth[tr[1]] > 0.0 || s.depth[tr[2]] > 0.0)
      s.wet[tr[0]] = s.wet[tr[1]] = s.wet[tr[2]] = 1;
  }
  const Eigen::Matrix3d Rt = pose.R_WB.transpose();
  for (std::size_t j = 0; j < nv; ++j) {
    const std::uint32_t i = s.order[j];
    s.p[i] = 0.0;
    s.u[i].setZero();
    s.u_B[i].setZero();
    if (!s.wet[i]) continue;
    const bool submerged = s.depth[i] > 0.0;
    if (!sub) {  // p = ρ g (η − z), hydrostatic to the local surface
      if (submerged) s.p[i] = rho * g * s.depth[i];
      continue;
    }
    SEAWAY_CHECK(j < nm, "a wet vertex above the highest crest");
    if (need_u) {
      s.u[i] = V3(s.qu[j], s.qv[j], s.qw[j]);
      s.u_B[i] = Rt * s.u[i];
    }
    if (submerged)  // no tension in the water
      s.p[i] = incident ? std::max(s.qp[j], 0.0) : rho * g * s.depth[i];
  }
}

void clip_panels(const PanelModel& m, PanelState& s) {
  s.integrals_fresh = false;
  std::size_t n = 0, nc = 0;
  std::array<ClipTriangle, 2> out;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tr = m.triangles[t];
    const std::array<double, 3> d = {s.depth[tr[0]], s.depth[tr[1]], s.depth[tr[2]]};
    if (d[0] > 0.0 && d[1] > 0.0 && d[2] > 0.0) {  // most wet panels: no clipping needed
      s.pieces[n++] = {std::uint32_t(t), -1};
      continue;
    }
    const int k = clip_triangle(d, out);
    for (int j = 0; j < k; ++j) {
      s.clipped[nc] = out[j];
      s.pieces[n++] = {std::uint32_t(t), std::int32_t(nc++)};
    }
  }
  s.n_pieces = n;
}

namespace {

// One submerged piece in body axes: vertices q, their pressure p and depth below the surface
// d, area × outward normal an, area A, centroid rc; a clipped piece interpolates its
// triangle's vertex values (barycentric weights), with p = d = 0 on surface crossings.
struct PieceGeometry {
  V3 q[3];
  double pv[3], dv[3];
  V3 an, rc;
  double A;
};

inline void load_piece(const PanelModel& m, const PanelState& s, const PanelState::Piece& pc,
                       PieceGeometry& g, V3* uq) {
  constexpr double kThird = 1.0 / 3.0;
  const auto& tr = m.triangles[pc.tri];
  if (pc.clip < 0) {  // a whole triangle: its constant body-frame data
    for (int v = 0; v < 3; ++v) {
      const std::uint32_t i = tr[v];
      g.q[v] = m.vertices_B[i];
      if (uq) uq[v] = s.u_B[i];
      g.pv[v] = s.p[i];
      g.dv[v] = s.depth[i];
    }
    g.an = m.area_normal_B[pc.tri];
    g.A = m.area_m2[pc.tri];
    g.rc = m.centroid_B[pc.tri];
    return;
  }
  for (int v = 0; v < 3; ++v) {
    const auto& w = s.clipped[pc.clip][v].w;
    g.q[v] = V3::Zero();
    if (uq) uq[v] = V3::Zero();
    g.pv[v] = 0.0;
    g.dv[v] = 0.0;
    for (int j = 0; j < 3; ++j) {
      if (w[j] == 0.0) continue;
      const std::uint32_t i = tr[j];
      g.q[v] += w[j] * m.vertices_B[i];
      if (uq) uq[v] += w[j] * s.u_B[i];
      g.pv[v] += w[j] * s.p[i];
      g.dv[v] += w[j] * s.depth[i];
    }
    if (s.clipped[pc.clip][v].on_surface)
      g.pv[v] = g.dv[v] = 0.0;  // the crossing lies on the surface: p = 0
  }
  g.an = 0.5 * (g.q[1] - g.q[0]).cross(g.q[2] - g.q[0]);
  g.A = g.an.norm();
  g.rc = (g.q[0] + g.q[1] + g.q[2]) * kThird;
}

}  // namespace

namespace {

// Integrated in body axes (the hull's triangles, normals, areas and centroids are constant
// there). Local accumulators (kept in registers), summed in piece order: deterministic.
template <bool kDrag>
PieceIntegrals integrate(const PanelModel& m, const PanelState& s, double rho, const Pose& pose,
                         const Twist& tw) {
  PieceIntegrals out;
  const Hull& hull = *m.hull;
  const V3 ez_B = pose.R_WB.row(2).transpose();  // world up in body axes
  V3 Fp = V3::Zero(), Mp = V3::Zero();
  V3 Fd = V3::Zero(), Md = V3::Zero(), Ff = V3::Zero(), Mf = V3::Zero();
  double wet_area = 0.0, volume = 0.0;
  // hull speed through the water for the friction Reynolds number Re = U L / ν (ITTC-57)
  double cf = 0.0;
  if (kDrag && hull.drag.skin_friction) {
    const double U = tw.v_WB.norm();
    cf = ittc57_friction_coefficient(U * m.waterline_length_m / hull.drag.kinematic_viscosity_m2_s);
  }
  const Eigen::Matrix3d& R = pose.R_WB;
  const V3 v_B = R.transpose() * tw.v_WB, w_B = R.transpose() * tw.w_WB;
  constexpr double kThird = 1.0 / 3.0, kTwelfth = 1.0 / 12.0;
  PieceGeometry g;
  V3 uq[3];
  for (std::size_t k = 0; k < s.n_pieces; ++k) {
    const auto& pc = s.pieces[k];
    load_piece(m, s, pc, g, kDrag ? uq : nullptr);
    if (!(g.A > 0.0)) continue;
    wet_area += g.A;
    // volume below the (piecewise-linear) surface: ∇ = ∫ (z − η) n_z dA, z − η = −depth
    volume -= ez_B.dot(g.an) * (g.dv[0] + g.dv[1] + g.dv[2]) * kThird;
    // pressure linear over the piece: F = −∫ p n dA = −an (p0 + p1 + p2)/3;
    // ∫ p r dA = (A/12)[(Σp)(Σr) + Σ p_i r_i] (exact for linear p), M = ∫ r × (−p n) dA
    const double sp = g.pv[0] + g.pv[1] + g.pv[2];
    const V3 S =
        ((3.0 * sp) * g.rc + g.pv[0] * g.q[0] + g.pv[1] * g.q[1] + g.pv[2] * g.q[2]) * kTwelfth;
    Fp -= g.an * (sp * kThird);
    Mp -= S.cross(g.an);
    if constexpr (kDrag) {
      const V3 uw = (uq[0] + uq[1] + uq[2]) * kThird;
      const V3 vrel = v_B + w_B.cross(g.rc) - uw;
      // a piece of a planar triangle has the triangle's unit normal
      const V3& n = m.normal_B[pc.tri];
      V3 fp, ff;
      if (m.steady_pressure_drag) {  // the pressure drag of the steady forward flow only
        fp = panel_pressure_drag(hull.drag, rho, g.A, n, v_B.x() * n.x());
        panel_friction(hull.drag, rho, cf, g.A, n, vrel, ff);
      } else {
        panel_drag(hull.drag, rho, cf, g.A, n, vrel, fp, ff);
      }
      Fd += fp;
      Md += g.rc.cross(fp);
      Ff += ff;
      Mf += g.rc.cross(ff);
    }
  }
  out.pressure.wrench = {Fp, Mp};
  out.pressure.wetted_area_m2 = wet_area;
  out.pressure.submerged_volume_m3 = volume;
  out.pressure.pieces = s.n_pieces;
  out.drag = {{Fd, Md}, {Ff, Mf}};
  return out;
}

}  // namespace

const PieceIntegrals& integrate_pieces(const PanelModel& m, PanelState& s, double rho,
                                       const Pose& pose, const Twist& tw, bool drag) {
  if (s.integrals_fresh && (s.integrals_drag || !drag)) return s.integrals;
  s.integrals = drag ? integrate<true>(m, s, rho, pose, tw) : integrate<false>(m, s, rho, pose, tw);
  s.integrals_fresh = true;
  s.integrals_drag = drag;
  return s.integrals;
}

BodyWrench hull_damping_wrench(const Hull& hull, const V3& v_B, const V3& w_B) {
  Eigen::Matrix<double, 6, 1> nu;
  nu << v_B, w_B;
  const Eigen::Matrix<double, 6, 1> tau = hull_damping(hull, nu);
  return {tau.head<3>(), tau.tail<3>()};
}

PanelResult integrate_panels(const PanelModel& m, PanelState& s, const ocean::WaveField& field,
                             double t, const Pose& pose, const Twist& tw,
                             const PanelOptions& opts) {
  (void)t;
  PanelResult r;
  const Eigen::Matrix3d& R = pose.R_WB;
  const PieceIntegrals& pi =
      integrate_pieces(m, s, field.options().density_kg_m3, pose, tw, opts.panel_drag);
  r.pressure = to_world(R, pi.pressure.wrench);
  r.wetted_area_m2 = pi.pressure.wetted_area_m2;
  r.submerged_volume_m3 = pi.pressure.submerged_volume_m3;
  r.pieces = pi.pressure.pieces;
  if (opts.panel_drag) {
    r.pressure_drag = to_world(R, pi.drag.pressure_drag);
    r.friction = to_world(R, pi.drag.friction);
  }
  if (opts.hull_damping)
    r.hull_damping =
        to_world(R, hull_damping_wrench(*m.hull, R.transpose() * tw.v_WB, R.transpose() * tw.w_WB));
  r.total = r.pressure;
  r.total += r.pressure_drag;
  r.total += r.friction;
  r.total += r.hull_damping;
  return r;
}

PanelResult evaluate_panels(const PanelModel& m, PanelState& s, const ocean::WaveField& field,
                            double t, const Pose& pose, const Twist& twist,
                            const PanelOptions& opts) {
  sample_waves(m, s, field, t, pose, opts);
  clip_panels(m, s);
  return integrate_panels(m, s, field, t, pose, twist, opts);
}

}  // namespace seaway::buoyancy
