#include "buoyancy/panel_forces.h"

#include <algorithm>
#include <cmath>

#include "buoyancy/damping.h"
#include "buoyancy/piece_kernel.h"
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
  const std::size_t nt = triangles.size();
  triangle_stride = (nt + 3) / 4 * 4;
  triangle_rows.resize(std::size_t(detail::kTriangleRows) * triangle_stride);
  auto row = [&](int r, std::size_t t) -> double& {
    return triangle_rows[r * triangle_stride + t];
  };
  for (int r = 0; r < detail::kTriangleRows; ++r)  // the padding lanes: nothing
    for (std::size_t t = nt; t < triangle_stride; ++t) row(r, t) = 0.0;
  for (std::size_t t = 0; t < nt; ++t) {
    for (int v = 0; v < 3; ++v)
      for (int c = 0; c < 3; ++c) row(detail::kQ0x + 3 * v + c, t) = vertices_B[triangles[t][v]][c];
    for (int c = 0; c < 3; ++c) {
      row(detail::kAnx + c, t) = area_normal_B[t][c];
      row(detail::kRcx + c, t) = centroid_B[t][c];
      row(detail::kNx + c, t) = normal_B[t][c];
    }
    row(detail::kArea, t) = area_m2[t];
  }
}

PanelState::PanelState(const PanelModel& m) {
  const std::size_t nv = m.vertices_B.size();
  for (auto* v : {&x, &y, &z, &eta, &depth, &p, &qx, &qy, &qz, &qeta, &qp, &qu, &qv, &qw})
    v->resize(nv);
  u.resize(nv);
  u_B.resize(nv);
  wet.resize(nv);
  maybe.resize(nv);
  order.resize(nv);
  eta_max.resize(nv);
  for (auto* v : {&last.eta_unramped, &last.x, &last.y}) v->resize(nv);
  // rows written by every clip_panels before they are read, but for the padding lanes
  const std::size_t st = m.triangle_stride;
  triangle_state.resize(std::size_t(detail::kStateRows) * st);
  for (int r = 0; r < detail::kStateRows; ++r)
    for (std::size_t t = m.triangles.size(); t < st; ++t) triangle_state[r * st + t] = 0.0;
  // a triangle is clipped into at most 2 pieces
  clipped_stride = (2 * m.triangles.size() + 3) / 4 * 4;
  clipped_rows.resize(std::size_t(detail::kTriangleRows) * clipped_stride);
  clipped_state.resize(std::size_t(detail::kStateRows) * clipped_stride);
}

void sample_waves(const PanelModel& m, PanelState& s, const ocean::WaveField& field, double t,
                  const Pose& pose, const PanelOptions& opts) {
  s.field = &field;
  s.integrals_fresh = false;
  const std::size_t nv = m.vertices_B.size();
  // raw pointers: the flag stores below would otherwise make the compiler reload every
  // vector's data pointer (a char store may alias anything)
  double *X = s.x.data(), *Y = s.y.data(), *Z = s.z.data();
  double *eta = s.eta.data(), *depth = s.depth.data(), *emax = s.eta_max.data();
  std::uint8_t *maybe = s.maybe.data(), *wet = s.wet.data();
  std::uint32_t* order = s.order.data();
  {
    const Eigen::Matrix3d& R = pose.R_WB;
    const V3& o = pose.p_WB;
    for (std::size_t i = 0; i < nv; ++i) {
      const V3 w = R * m.vertices_B[i] + o;
      X[i] = w.x();
      Y[i] = w.y();
      Z[i] = w.z();
    }
  }
  const double rho = field.options().density_kg_m3, g = field.options().gravity_m_s2;
  const bool incident = opts.pressure == PressureModel::kIncident;
  const bool need_u = opts.panel_drag;
  const bool sub = incident || need_u;
  // A vertex can be wet only if one of its triangles reaches below the surface, so below a
  // bound on η at its vertices: the highest crest r Σa, or, from the last sample of the same
  // sea, η there moved by at most r (Σak |Δx| + Σaω |Δt|) (WaveField::max_slope). Both are
  // padded for the float kernel's error (≤ 1e-6 Σa, once in each sample). The vertices of
  // triangles that can be wet get η, pressure and velocity in the one query, ordered first;
  // the others are dry for certain and need nothing.
  const double r = field.ramp(t), suma = field.max_crest_m();
  std::size_t nm = 0;
  ocean::KinematicsBatch q;
  if (sub) {
    const double cap = r * suma * (1.0 + 1e-4) + 1e-6;
    const auto& last = s.last;
    if (last.valid && last.field_serial == field.serial() &&
        field.options().gerstner_steepness == 0.0) {
      const double k1 = field.max_slope(), w1 = field.max_elevation_rate() * std::abs(t - last.t);
      const double pad = 1e-5 * suma + 1e-9;
      const double *le = last.eta_unramped.data(), *lx = last.x.data(), *ly = last.y.data();
      for (std::size_t i = 0; i < nv; ++i) {
        const double dx = X[i] - lx[i], dy = Y[i] - ly[i];
        const double moved = std::sqrt(dx * dx + dy * dy);
        emax[i] = std::min(cap, r * (le[i] + k1 * moved + w1 + pad) + 1e-9);
      }
    } else {
      std::fill(emax, emax + nv, cap);
    }
    std::fill(maybe, maybe + nv, std::uint8_t{0});
    for (const auto& tr : m.triangles)
      if (Z[tr[0]] < emax[tr[0]] || Z[tr[1]] < emax[tr[1]] || Z[tr[2]] < emax[tr[2]])
        maybe[tr[0]] = maybe[tr[1]] = maybe[tr[2]] = 1;
    double *qx = s.qx.data(), *qy = s.qy.data(), *qz = s.qz.data();
    for (std::size_t i = 0; i < nv; ++i) {
      if (!maybe[i]) continue;
      order[nm] = std::uint32_t(i);
      qx[nm] = X[i];
      qy[nm] = Y[i];
      qz[nm++] = Z[i];
    }
    std::size_t k = nm;
    for (std::size_t i = 0; i < nv; ++i)
      if (!maybe[i]) order[k++] = std::uint32_t(i);
    q.n = nm;
    q.x = qx;
    q.y = qy;
    q.z = qz;
    if (incident) q.p = s.qp.data();
    if (need_u) {
      q.u = s.qu.data();
      q.v = s.qv.data();
      q.w = s.qw.data();
    }
  } else {  // p = ρ g (η − z) only: η everywhere, in vertex order
    for (std::size_t i = 0; i < nv; ++i) order[i] = std::uint32_t(i);
    q.n = nv;
    q.x = X;
    q.y = Y;
  }
  q.eta = s.qeta.data();
  ocean::BatchOptions bo;
  bo.parallel = false;
  bo.simd = opts.fast_kinematics;
  if (q.n > 0) field.kinematics(q, t, bo);
  const double* qeta = s.qeta.data();
  for (std::size_t j = 0; j < q.n; ++j) eta[order[j]] = qeta[j];
  for (std::size_t j = q.n; j < nv; ++j) eta[order[j]] = emax[order[j]];  // dry: the bound
  for (std::size_t i = 0; i < nv; ++i) {
    depth[i] = eta[i] - Z[i];
    wet[i] = 0;
  }
  // kept for the next sample's bound (an upper bound on η/r is enough; none after r = 0)
  s.last.valid = sub && r > 0.0;
  if (s.last.valid) {
    s.last.field_serial = field.serial();
    s.last.t = t;
    const double inv_r = 1.0 / r;
    double *le = s.last.eta_unramped.data(), *lx = s.last.x.data(), *ly = s.last.y.data();
    for (std::size_t i = 0; i < nv; ++i) {
      le[i] = eta[i] * inv_r;
      lx[i] = X[i];
      ly[i] = Y[i];
    }
  }
  for (const auto& tr : m.triangles)
    if (depth[tr[0]] > 0.0 || depth[tr[1]] > 0.0 || depth[tr[2]] > 0.0)
      wet[tr[0]] = wet[tr[1]] = wet[tr[2]] = 1;
  double* p = s.p.data();
  V3 *u = s.u.data(), *u_B = s.u_B.data();
  std::fill(p, p + nv, 0.0);
  std::fill(u, u + nv, V3::Zero());
  std::fill(u_B, u_B + nv, V3::Zero());
  if (!sub) {  // p = ρ g (η − z), hydrostatic to the local surface
    for (std::size_t i = 0; i < nv; ++i)
      if (wet[i] && depth[i] > 0.0) p[i] = rho * g * depth[i];
    return;
  }
  for (std::size_t j = nm; j < nv; ++j)
    SEAWAY_CHECK(!wet[order[j]], "a wet vertex above the bound on the surface");
  const Eigen::Matrix3d Rt = pose.R_WB.transpose();
  const double *qp = s.qp.data(), *qu = s.qu.data(), *qv = s.qv.data(), *qw = s.qw.data();
  for (std::size_t j = 0; j < nm; ++j) {
    const std::uint32_t i = order[j];
    if (!wet[i]) continue;
    if (need_u) {
      u[i] = V3(qu[j], qv[j], qw[j]);
      u_B[i] = Rt * u[i];
    }
    if (depth[i] > 0.0)  // no tension in the water
      p[i] = incident ? std::max(qp[j], 0.0) : rho * g * depth[i];
  }
}

void clip_panels(const PanelModel& m, PanelState& s) {
  s.integrals_fresh = false;
  std::size_t nw = 0, nc = 0;
  std::array<ClipTriangle, 2> out;
  const std::size_t st = m.triangle_stride, cs = s.clipped_stride;
  double* row = s.triangle_state.data();
  double* crow = s.clipped_rows.data();
  double* cstate = s.clipped_state.data();
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tr = m.triangles[t];
    const std::array<double, 3> d = {s.depth[tr[0]], s.depth[tr[1]], s.depth[tr[2]]};
    const bool whole = d[0] > 0.0 && d[1] > 0.0 && d[2] > 0.0;  // most wet panels
    row[detail::kMask * st + t] = whole ? 1.0 : 0.0;
    if (whole) {
      const V3 us = s.u_B[tr[0]] + s.u_B[tr[1]] + s.u_B[tr[2]];
      row[detail::kP0 * st + t] = s.p[tr[0]];
      row[detail::kP1 * st + t] = s.p[tr[1]];
      row[detail::kP2 * st + t] = s.p[tr[2]];
      row[detail::kDepthSum * st + t] = d[0] + d[1] + d[2];
      row[detail::kUsx * st + t] = us.x();
      row[detail::kUsy * st + t] = us.y();
      row[detail::kUsz * st + t] = us.z();
      ++nw;
      continue;
    }
    for (int r = detail::kP0; r < detail::kStateRows; ++r) row[r * st + t] = 0.0;
    const int k = clip_triangle(d, out);
    // each piece a triangle of its own: its vertices, pressures, depths and velocities
    // interpolated (barycentric weights), with p = d = 0 at the surface crossings
    for (int j = 0; j < k; ++j, ++nc) {
      V3 q[3], us = V3::Zero();
      double pv[3], dsum = 0.0;
      for (int v = 0; v < 3; ++v) {
        const auto& w = out[j][v].w;
        q[v] = V3::Zero();
        pv[v] = 0.0;
        double dv = 0.0;
        for (int c = 0; c < 3; ++c) {
          if (w[c] == 0.0) continue;
          const std::uint32_t i = tr[c];
          q[v] += w[c] * m.vertices_B[i];
          us += w[c] * s.u_B[i];
          pv[v] += w[c] * s.p[i];
          dv += w[c] * s.depth[i];
        }
        if (out[j][v].on_surface) pv[v] = dv = 0.0;  // the crossing lies on the surface
        dsum += dv;
      }
      const V3 an = 0.5 * (q[1] - q[0]).cross(q[2] - q[0]);
      const V3 rc = (q[0] + q[1] + q[2]) * (1.0 / 3.0);
      const double area = an.norm();
      for (int v = 0; v < 3; ++v)
        for (int c = 0; c < 3; ++c) crow[(detail::kQ0x + 3 * v + c) * cs + nc] = q[v][c];
      const V3& n = m.normal_B[t];  // a piece of a planar triangle has its unit normal
      for (int c = 0; c < 3; ++c) {
        crow[(detail::kAnx + c) * cs + nc] = an[c];
        crow[(detail::kRcx + c) * cs + nc] = rc[c];
        crow[(detail::kNx + c) * cs + nc] = n[c];
        cstate[(detail::kUsx + c) * cs + nc] = us[c];
      }
      crow[detail::kArea * cs + nc] = area;
      const bool some = area > 0.0;  // a sliver of zero area adds nothing
      cstate[detail::kMask * cs + nc] = some ? 1.0 : 0.0;
      cstate[detail::kP0 * cs + nc] = some ? pv[0] : 0.0;
      cstate[detail::kP1 * cs + nc] = some ? pv[1] : 0.0;
      cstate[detail::kP2 * cs + nc] = some ? pv[2] : 0.0;
      cstate[detail::kDepthSum * cs + nc] = some ? dsum : 0.0;
    }
  }
  // the lanes past the last piece add nothing (and read nothing left uninitialised)
  for (std::size_t k = nc; k < (nc + 3) / 4 * 4; ++k) {
    for (int r = 0; r < detail::kTriangleRows; ++r) crow[r * cs + k] = 0.0;
    for (int r = 0; r < detail::kStateRows; ++r) cstate[r * cs + k] = 0.0;
  }
  s.n_whole = nw;
  s.n_clipped = nc;
}

namespace {

// Integrated in body axes (the hull's triangles, normals, areas and centroids are constant
// there) by the vectorised kernel (buoyancy/piece_kernel.h): the whole submerged triangles,
// then the clipped pieces; the two sums added in that order (deterministic).
PieceIntegrals integrate(const PanelModel& m, const PanelState& s, double rho, const Pose& pose,
                         const Twist& tw, bool drag) {
  const Hull& hull = *m.hull;
  // hull speed through the water for the friction Reynolds number Re = U L / ν (ITTC-57)
  double cf = 0.0;
  if (drag && hull.drag.skin_friction) {
    const double U = tw.v_WB.norm();
    cf = ittc57_friction_coefficient(U * m.waterline_length_m / hull.drag.kinematic_viscosity_m2_s);
  }
  const Eigen::Matrix3d& R = pose.R_WB;
  const V3 ez_B = R.row(2).transpose();  // world up in body axes
  const V3 v_B = R.transpose() * tw.v_WB, w_B = R.transpose() * tw.w_WB;
  detail::WholeTriangles in;
  for (int c = 0; c < 3; ++c) {
    in.ez[c] = ez_B[c];
    in.v[c] = v_B[c];
    in.w[c] = w_B[c];
  }
  in.with_drag = drag;
  in.steady_pressure_drag = m.steady_pressure_drag;
  in.linear = hull.drag.linear_pressure_pa_s_m;
  in.half_rho_cd_pressure = 0.5 * rho * hull.drag.cd_pressure;
  in.half_rho_cd_suction = 0.5 * rho * hull.drag.cd_suction;
  in.friction =
      hull.drag.skin_friction && cf > 0.0 ? 0.5 * rho * cf * (1.0 + hull.drag.form_factor) : 0.0;
  detail::WholeTriangleSums whole, cut;
  in.n = in.stride = m.triangle_stride;
  in.geometry = m.triangle_rows.data();
  in.state = s.triangle_state.data();
  detail::integrate_whole(in, whole, true);
  in.n = (s.n_clipped + 3) / 4 * 4;
  in.stride = s.clipped_stride;
  in.geometry = s.clipped_rows.data();
  in.state = s.clipped_state.data();
  detail::integrate_whole(in, cut, true);
  auto sum = [](const double* a, const double* b) {
    return V3(a[0] + b[0], a[1] + b[1], a[2] + b[2]);
  };
  PieceIntegrals out;
  out.pressure.wrench = {sum(whole.pressure_force, cut.pressure_force),
                         sum(whole.pressure_moment, cut.pressure_moment)};
  out.pressure.wetted_area_m2 = whole.area + cut.area;
  out.pressure.submerged_volume_m3 = whole.volume + cut.volume;
  out.pressure.pieces = s.n_whole + s.n_clipped;
  if (drag)
    out.drag = {{sum(whole.drag_force, cut.drag_force), sum(whole.drag_moment, cut.drag_moment)},
                {sum(whole.friction_force, cut.friction_force),
                 sum(whole.friction_moment, cut.friction_moment)}};
  return out;
}

}  // namespace

const PieceIntegrals& integrate_pieces(const PanelModel& m, PanelState& s, double rho,
                                       const Pose& pose, const Twist& tw, bool drag) {
  if (s.integrals_fresh && (s.integrals_drag || !drag)) return s.integrals;
  s.integrals = integrate(m, s, rho, pose, tw, drag);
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
