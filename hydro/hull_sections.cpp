#include "hydro/hull_sections.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace seaway::hydro {

namespace {
using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

struct Segment {
  Vector2d a, b;  // (y, z)
};

std::vector<Segment> slice(const buoyancy::TriMesh& m, double x) {
  std::vector<Segment> out;
  for (const auto& t : m.triangles) {
    Vector2d pts[3];
    int n = 0;
    for (int e = 0; e < 3 && n < 3; ++e) {
      const Vector3d& p = m.vertices[t[e]];
      const Vector3d& q = m.vertices[t[(e + 1) % 3]];
      const double dp = p.x() - x, dq = q.x() - x;
      if ((dp < 0.0) != (dq < 0.0)) {
        const double s = dp / (dp - dq);
        const Vector3d r = p + s * (q - p);
        pts[n++] = Vector2d(r.y(), r.z());
      }
    }
    if (n == 2) out.push_back({pts[0], pts[1]});
  }
  return out;
}

// max |y| where the horizontal line at height z crosses the cut (−1 when it does not)
double half_breadth(const std::vector<Segment>& segs, double z) {
  double b = -1.0;
  for (const auto& s : segs) {
    const double za = s.a.y(), zb = s.b.y();
    if ((za - z) * (zb - z) > 0.0 || za == zb) continue;
    const double t = (z - za) / (zb - za);
    b = std::max(b, std::abs(s.a.x() + t * (s.b.x() - s.a.x())));
  }
  return b;
}
}  // namespace

Section cut_section(const buoyancy::TriMesh& mesh, double x, int panels) {
  const std::vector<Segment> segs = slice(mesh, x);
  Section s;
  double zmin = 0.0;
  for (const auto& g : segs) zmin = std::min({zmin, g.a.y(), g.b.y()});
  if (segs.empty() || zmin > -1e-9) return s;
  // fine polyline waterline → keel from the half-breadth at 200 levels
  std::vector<Vector2d> poly;
  const int levels = 200;
  for (int i = 0; i <= levels; ++i) {
    const double u = static_cast<double>(i) / levels;
    const double z = zmin * (i == levels ? 1.0 - 1e-9 : u);
    const double b = half_breadth(segs, z == 0.0 ? -1e-12 : z);
    if (b >= 0.0) poly.push_back({b, z});
  }
  if (poly.size() < 2) return s;
  poly.front().y() = 0.0;
  if (poly.back().x() > 1e-9 * (1.0 + poly.front().x())) poly.push_back({0.0, poly.back().y()});
  poly.back().x() = 0.0;
  if (poly.front().x() <= 1e-9) return s;  // no waterline breadth
  // arc length, then nodes at s_k = S·g(k/n) with g half uniform, half cosine (graded
  // towards both ends, where the waterline corner and the keel need the resolution)
  std::vector<double> arc(poly.size(), 0.0);
  for (std::size_t i = 1; i < poly.size(); ++i)
    arc[i] = arc[i - 1] + (poly[i] - poly[i - 1]).norm();
  const double S = arc.back();
  std::size_t j = 0;
  for (int k = 0; k <= panels; ++k) {
    const double u = static_cast<double>(k) / panels;
    const double g = 0.5 * u + 0.5 * 0.5 * (1.0 - std::cos(kPi * u));
    const double sk = S * g;
    while (j + 2 < poly.size() && arc[j + 1] < sk) ++j;
    const double t =
        arc[j + 1] > arc[j] ? std::clamp((sk - arc[j]) / (arc[j + 1] - arc[j]), 0.0, 1.0) : 0.0;
    s.nodes.push_back(poly[j] + t * (poly[j + 1] - poly[j]));
  }
  s.nodes.front() = poly.front();
  s.nodes.back() = poly.back();
  return s;
}

HullStations cut_stations(const buoyancy::Hull& hull, int stations, int panels, double g) {
  if (stations < 2) throw Error(hull.source + ": strip theory: stations: need at least 2");
  buoyancy::EquilibriumOptions eo;
  eo.free_heel = false;
  buoyancy::FloatingAttitude a0;
  if (hull.design_draft_m) a0.draft_m = *hull.design_draft_m;
  const buoyancy::Equilibrium eq = buoyancy::solve_equilibrium(hull.mesh_H, hull.mass_kg, hull.cg_H,
                                                               hull.water_density_kg_m3, g, eo, a0);
  HullStations hs;
  hs.hydrostatics = eq.hydrostatics;
  const Eigen::Isometry3d pose = buoyancy::attitude_pose(eq.hydrostatics.attitude);
  const Vector3d g_w = pose * hull.cg_H;
  hs.z_g_m = g_w.z();
  hs.mesh = hull.mesh_H;
  for (auto& v : hs.mesh.vertices) {
    v = pose * v;
    v.x() -= g_w.x();
    v.y() -= g_w.y();
  }
  // waterline ends: the x range of the immersed part
  double xa = INFINITY, xf = -INFINITY;
  for (const auto& t : hs.mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      const Vector3d& p = hs.mesh.vertices[t[e]];
      const Vector3d& q = hs.mesh.vertices[t[(e + 1) % 3]];
      if (p.z() <= 0.0) {
        xa = std::min(xa, p.x());
        xf = std::max(xf, p.x());
      }
      if ((p.z() < 0.0) != (q.z() < 0.0)) {
        const double s = p.z() / (p.z() - q.z());
        const double x = p.x() + s * (q.x() - p.x());
        xa = std::min(xa, x);
        xf = std::max(xf, x);
      }
    }
  }
  if (!(xf > xa)) throw Error(hull.source + ": strip theory: the hull has no immersed length");
  hs.x_aft_m = xa;
  hs.x_fwd_m = xf;
  hs.waterline_length_m = xf - xa;
  const double dx = (xf - xa) / stations;
  for (int i = 0; i < stations; ++i) {
    const double x = xa + (i + 0.5) * dx;
    hs.x_m.push_back(x);
    hs.weight_m.push_back(dx);
    hs.sections.push_back(cut_section(hs.mesh, x, panels));
  }
  hs.transom = cut_section(hs.mesh, xa + 1e-4 * (xf - xa), panels);
  double amax = 0.0;
  for (const auto& s : hs.sections) amax = std::max(amax, s.area());
  hs.transom_area_m2 = hs.transom.area();
  if (hs.transom_area_m2 < 0.02 * amax) {  // a pointed or cruiser stern: no transom terms
    hs.transom = Section{};
    hs.transom_area_m2 = 0.0;
  }
  return hs;
}

}  // namespace seaway::hydro
