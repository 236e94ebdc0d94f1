// The 3D panel method (hydro/panel_method.h): formulation, sources and limits there.
#include "hydro/panel_method.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>

#include "buoyancy/clipping.h"
#include "buoyancy/hydrostatics.h"
#include "core/error.h"
#include "core/thread_pool.h"
#include "hydro/green_function.h"
#include "hydro/green_function_depth.h"
#include "hydro/interior_lid.h"

// LAPACK through LAPACKE (Debian liblapacke on OpenBLAS) for the complex LU: std::complex as
// its complex type (the layout LAPACKE documents for C++)
#define lapack_complex_double std::complex<double>
#define lapack_complex_float std::complex<float>
#include <lapacke.h>
extern "C" void openblas_set_num_threads(int);

namespace seaway::hydro {
namespace {

using cd = std::complex<double>;
using V3 = Eigen::Vector3d;
using MatC = Eigen::Matrix<cd, Eigen::Dynamic, Eigen::Dynamic>;
constexpr double kPi = std::numbers::pi;

struct Panel {
  std::array<V3, 3> v;
  V3 c, n;                     // centroid, unit normal into the fluid (outward from the hull)
  double area = 0;             // [m²]
  double size = 0;             // longest edge [m]
  std::array<double, 6> gn{};  // generalised normal (n, (c − ref) × n)
  std::vector<V3> q;           // 9 quadrature points (3×3 sub-triangle centroids), weight area/9
};

Panel make_panel(const V3& a, const V3& b, const V3& c, const V3& ref) {
  Panel p;
  p.v = {a, b, c};
  p.c = (a + b + c) / 3.0;
  const V3 cr = (b - a).cross(c - a);
  p.area = 0.5 * cr.norm();
  p.n = cr / cr.norm();
  p.size = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  const V3 m = (p.c - ref).cross(p.n);
  p.gn = {p.n.x(), p.n.y(), p.n.z(), m.x(), m.y(), m.z()};
  // barycentric centroids of the 9 sub-triangles of a 3×3 subdivision
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j + i < 3; ++j) {
      // upward sub-triangle (i, j)
      const double u = (i + 1.0 / 3.0) / 3.0, w = (j + 1.0 / 3.0) / 3.0;
      p.q.push_back(a + u * (b - a) + w * (c - a));
      if (i + j < 2) {  // downward one
        const double u2 = (i + 2.0 / 3.0) / 3.0, w2 = (j + 2.0 / 3.0) / 3.0;
        p.q.push_back(a + u2 * (b - a) + w2 * (c - a));
      }
    }
  return p;
}

// ∫_T dS / |x − ξ| and its gradient in x over a plane triangle T (vertices v, unit normal n
// with v counter-clockwise about n): Newman (1986) eqs. for a source panel,
//   S = Σ_i d_i Q_i − |h| Ω,  ∇S = −Σ_i Q_i ν_i − sgn(h) Ω n,
// d_i = (v_i − x)·ν_i, ν_i = e_i × n the outward in-plane edge normal, Q_i =
// ln[(R_i + R_{i+1} + s_i)/(R_i + R_{i+1} − s_i)] = ∫_edge dl/r, h = (x − v_0)·n, Ω the solid
// angle of T seen from x (van Oosterom & Strackee 1983: tan(Ω/2) = |a·(b×c)| / (abc + (a·b)c +
// (a·c)b + (b·c)a)). Exact for any x; at h = 0 the normal part is the principal value 0.
struct Rankine {
  double S = 0;
  V3 grad = V3::Zero();
};
Rankine rankine(const std::array<V3, 3>& v, const V3& n, const V3& x) {
  Rankine out;
  std::array<V3, 3> r;
  std::array<double, 3> R;
  for (int i = 0; i < 3; ++i) {
    r[i] = v[i] - x;
    R[i] = r[i].norm();
  }
  double h = -(r[0].dot(n));  // (x − v0)·n
  // in the panel's plane (the collocation point of the panel itself): the principal value,
  // no normal part (the solid angle would be 2π with the sign of the round-off in h)
  if (std::abs(h) < 1e-12 * (R[0] + R[1] + R[2])) h = 0.0;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const V3 e = v[j] - v[i];
    const double s = e.norm();
    const V3 nu = e.cross(n) / s;
    const double num = R[i] + R[j] + s, den = R[i] + R[j] - s;
    if (den <= 1e-14 * num) continue;  // x on the edge line segment: measure-zero, skip
    const double Q = std::log(num / den);
    out.S += r[i].dot(nu) * Q;
    out.grad -= Q * nu;
  }
  const double trip = r[0].dot(r[1].cross(r[2]));
  const double den =
      R[0] * R[1] * R[2] + r[0].dot(r[1]) * R[2] + r[0].dot(r[2]) * R[1] + r[1].dot(r[2]) * R[0];
  if (h == 0.0) return out;
  const double omega = 2.0 * std::atan2(std::abs(trip), den);
  out.S -= std::abs(h) * omega;
  out.grad -= (h > 0 ? 1.0 : -1.0) * omega * n;
  return out;
}

std::array<V3, 3> mirrored(const std::array<V3, 3>& v, double plane_z = 0.0) {
  std::array<V3, 3> m = v;
  for (auto& p : m) p.z() = 2.0 * plane_z - p.z();
  return m;
}

// The wave part of G (what is beyond its Rankine parts, integrated analytically): deep water
// (hydro/green_function.h: G − 1/r − 1/r₁, a function of R and z + ζ) or finite depth
// (hydro/green_function_depth.h: G − 1/r − 1/r₁ − 1/r₂, of R, z and ζ). The gradient is
// returned as (∂x, ∂y, ∂z, ∂ζ) — in deep water ∂ζ = ∂z.
struct WaveKernel {
  double K = 0.0;
  const FiniteDepthGreen* depth = nullptr;  // null: deep water
  DepthWaveGreen eval(double R, double z, double zeta) const {
    if (depth) return depth->wave(R, z, zeta);
    const WaveGreen g = deep_wave_green(K, R, std::min(z + zeta, 0.0));
    return {g.G, g.dG_dR, g.dG_dz, g.dG_dz};
  }
};

// wave part ∫ over panel j of G_w(x; ξ) and (∇_x, ∂_ζ) G_w, by the n points pts (weight
// area/n; a pointer and a count, so a one-point rule needs no temporary vector)
void add_wave(const WaveKernel& wk, const V3& x, const V3* pts, std::size_t n, double area, cd& G,
              Eigen::Vector4cd& dG) {
  const double w = area / double(n);
  for (std::size_t k = 0; k < n; ++k) {
    const V3& xi = pts[k];
    const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
    const double R = std::sqrt(dx * dx + dy * dy);  // (hypot's care for overflow costs 8 %)
    const DepthWaveGreen g = wk.eval(R, x.z(), xi.z());
    G += w * g.G;
    if (R > 1e-12) {
      dG[0] += w * g.dG_dR * (dx / R);
      dG[1] += w * g.dG_dR * (dy / R);
    }
    dG[2] += w * g.dG_dz;
    dG[3] += w * g.dG_dzeta;
  }
}

// The reflection group the panels have (hydro/panel_method.h, "Symmetry"): element g maps
// panel i to perm[g][i] (g = 0 the identity); chi[c][g] the characters; reps the lowest index
// of every orbit, ascending (so the body's come first: nb_reps of them).
struct Symmetry {
  std::vector<std::vector<std::size_t>> perm;
  std::vector<std::vector<double>> chi;
  std::vector<std::array<double, 2>> flip;  // per g: the signs it gives x and y
  std::vector<std::size_t> reps;
  std::size_t nb_reps = 0;
  std::string planes;
  double x0 = 0.0, y0 = 0.0, tol = 0.0;  // the mirror planes x = x0, y = y0; pairing tolerance
};

// The panel paired with each panel by the mirror `axis` (0: x, 1: y) about `plane`, or empty
// when one has no partner within `tol` (centroid and vertex set), is its own mirror image, or
// changes between body and lid. O(N log N): sorted by the centroid's other horizontal coordinate.
std::vector<std::size_t> mirror_pairs(const std::vector<Panel>& P, std::size_t Nb, int axis,
                                      double plane, double tol) {
  const int other = 1 - axis;
  std::vector<std::size_t> order(P.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return P[a].c[other] < P[b].c[other]; });
  auto mirror = [&](V3 v) {
    v[axis] = 2.0 * plane - v[axis];
    return v;
  };
  std::vector<std::size_t> perm(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const V3 m = mirror(P[i].c);
    auto it = std::lower_bound(order.begin(), order.end(), m[other] - tol,
                               [&](std::size_t a, double v) { return P[a].c[other] < v; });
    std::size_t found = P.size();
    for (; it != order.end() && P[*it].c[other] <= m[other] + tol; ++it) {
      const Panel& q = P[*it];
      if ((q.c - m).norm() > tol) continue;
      bool all = true;  // each mirrored vertex of i is a vertex of the candidate
      for (const V3& v : P[i].v) {
        const V3 mv = mirror(v);
        all = all && ((q.v[0] - mv).norm() <= tol || (q.v[1] - mv).norm() <= tol ||
                      (q.v[2] - mv).norm() <= tol);
      }
      if (all) {
        found = *it;
        break;
      }
    }
    if (found == P.size() || found == i || ((found < Nb) != (i < Nb))) return {};
    perm[i] = found;
  }
  for (std::size_t i = 0; i < P.size(); ++i)
    if (perm[perm[i]] != i) return {};
  return perm;
}

// The symmetry to use, by the option: kAuto takes what the panels have, kNone nothing; the
// explicit planes throw Error naming `where` when the panels do not have them.
Symmetry find_symmetry(const std::vector<Panel>& P, std::size_t Nb, PanelSymmetry want,
                       const std::string& where) {
  Symmetry s;
  const std::size_t N = P.size();
  std::vector<std::size_t> id(N);
  for (std::size_t i = 0; i < N; ++i) id[i] = i;
  s.perm.push_back(id);
  s.flip.push_back({1.0, 1.0});
  if (want != PanelSymmetry::kNone) {
    // the mirror planes through the middle of the body panels' extent; tolerance 1e-9 of it
    V3 lo = P[0].v[0], hi = lo;
    for (std::size_t i = 0; i < Nb; ++i)
      for (const V3& v : P[i].v) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
    const double tol = 1e-9 * std::max(1.0, (hi - lo).norm());
    s.x0 = 0.5 * (lo.x() + hi.x());
    s.y0 = 0.5 * (lo.y() + hi.y());
    s.tol = tol;
    const bool ask_y = want != PanelSymmetry::kForeAft,
               ask_x = want != PanelSymmetry::kPortStarboard;
    std::vector<std::size_t> py, px;
    if (ask_y) py = mirror_pairs(P, Nb, 1, s.y0, tol);
    if (ask_x) px = mirror_pairs(P, Nb, 0, s.x0, tol);
    auto refuse = [&](const char* plane) {
      throw Error(where + ": panel method: symmetry: the wetted panels" +
                  std::string(N > Nb ? " (with the lid's)" : "") + " are not symmetric " + plane +
                  " (every panel needs a mirror image within 1e-9 of the mesh size); use "
                  "\"auto\" or \"none\"");
    };
    if (want != PanelSymmetry::kAuto) {
      if (ask_y && py.empty()) refuse("port/starboard (y -> -y)");
      if (ask_x && px.empty()) refuse("fore/aft (x -> -x)");
    }
    if (!py.empty()) {
      s.perm.push_back(py);
      s.flip.push_back({1.0, -1.0});
      s.planes += "y";
    }
    if (!px.empty()) {
      s.perm.push_back(px);
      s.flip.push_back({-1.0, 1.0});
      s.planes += "x";
    }
    if (!py.empty() && !px.empty()) {
      std::vector<std::size_t> pxy(N);
      for (std::size_t i = 0; i < N; ++i) pxy[i] = px[py[i]];
      // an orbit of four distinct panels (no panel is its own image under the rotation)
      bool ok = true;
      for (std::size_t i = 0; i < N; ++i) ok = ok && pxy[i] != i && px[py[i]] == py[px[i]];
      if (ok) {
        s.perm.push_back(pxy);
        s.flip.push_back({-1.0, -1.0});
      } else if (want == PanelSymmetry::kBoth) {
        refuse("under both mirrors at once (a panel is its own image by x, y -> -x, -y)");
      } else {  // keep the port/starboard plane alone
        s.perm.resize(2);
        s.flip.resize(2);
        s.planes = "y";
      }
    }
  }
  const std::size_t ng = s.perm.size();
  // characters: the sign of each generator (y, x) independently
  for (std::size_t c = 0; c < ng; ++c) {
    std::vector<double> chi(ng);
    for (std::size_t g = 0; g < ng; ++g) {
      // element g = product of generators with bits of g (1: first, 2: second); character c
      // takes −1 on generator k when bit k of c is set
      chi[g] = (__builtin_popcount(unsigned(g & c)) % 2) ? -1.0 : 1.0;
    }
    s.chi.push_back(chi);
  }
  for (std::size_t i = 0; i < N; ++i) {
    bool lowest = true;
    for (std::size_t g = 1; g < ng; ++g) lowest = lowest && i < s.perm[g][i];
    if (lowest) s.reps.push_back(i);
    if (lowest && i < Nb) ++s.nb_reps;
  }
  SEAWAY_CHECK(s.reps.size() * ng == N, "panel method symmetry orbits");
  return s;
}

// The waterline cut to the side p[axis] ≥ c of a mirror plane and closed along it, so the lid
// of a symmetric body can be meshed on half its waterplane and mirrored (its panels then pair
// up exactly). For loops counter-clockwise seen from above (interior on the left), where one
// leaves the half it is joined to the next entry along the cut line, walking with the half on
// the left (+x along y = c, −y along x = c; the other way for clockwise loops). Empty when the
// crossings do not alternate.
using Segments = std::vector<std::pair<V3, V3>>;
Segments cut_waterline(const Segments& segs, int axis, double c, double tol) {
  Segments out;
  std::vector<V3> ends, starts;  // candidate exits and entries on the line
  for (auto [p, q] : segs) {
    double fp = p[axis] - c, fq = q[axis] - c;
    if (std::abs(fp) < tol) fp = 0.0, p[axis] = c;
    if (std::abs(fq) < tol) fq = 0.0, q[axis] = c;
    if (fp <= 0.0 && fq <= 0.0) continue;  // outside, or on the line: the closure replaces it
    if (fp < 0.0) {
      p = p + (fp / (fp - fq)) * (q - p);
      p[axis] = c;
    } else if (fq < 0.0) {
      q = p + (fp / (fp - fq)) * (q - p);
      q[axis] = c;
    }
    out.emplace_back(p, q);
    if (p[axis] == c) starts.push_back(p);
    if (q[axis] == c) ends.push_back(q);
  }
  auto near_any = [&](const V3& x, const std::vector<V3>& v) {
    for (const V3& y : v)
      if ((x - y).norm() < 2.0 * tol) return true;
    return false;
  };
  // on the line, an end that no kept segment continues is an exit; a start nothing leads to,
  // an entry
  std::vector<std::pair<double, int>> marks;  // (coordinate along the walk, +1 exit / −1 entry)
  std::vector<V3> pts;
  const int along = 1 - axis;
  // the loops' sense (buoyancy/clipping.h leaves them clockwise seen from above): the shoelace
  // sum over all segments; clockwise walks the other way along the cut
  double twice_area = 0.0;
  for (const auto& [p, q] : segs) twice_area += p.x() * q.y() - q.x() * p.y();
  const double dir = (axis == 1 ? 1.0 : -1.0) * (twice_area >= 0.0 ? 1.0 : -1.0);
  for (const V3& e : ends)
    if (!near_any(e, starts)) {
      marks.emplace_back(dir * e[along], int(pts.size()) + 1);
      pts.push_back(e);
    }
  for (const V3& b : starts)
    if (!near_any(b, ends)) {
      marks.emplace_back(dir * b[along], -(int(pts.size()) + 1));
      pts.push_back(b);
    }
  std::sort(marks.begin(), marks.end());
  if (marks.size() % 2) return {};
  for (std::size_t k = 0; k < marks.size(); k += 2) {
    if (!(marks[k].second > 0 && marks[k + 1].second < 0)) return {};
    out.emplace_back(pts[std::size_t(marks[k].second - 1)],
                     pts[std::size_t(-marks[k + 1].second - 1)]);
  }
  return out;
}

// out(a, b) = Σ_g χ_c(g) rows(a, perm_g(r_b)) for b < ncols (representatives): the reduced
// matrix of character c from the representative rows of the full one
template <class M>
M reduce(const M& rows, const Symmetry& s, std::size_t c, std::size_t ncols) {
  M out = M::Zero(rows.rows(), Eigen::Index(ncols));
  for (std::size_t g = 0; g < s.perm.size(); ++g)
    for (std::size_t b = 0; b < ncols; ++b)
      out.col(Eigen::Index(b)) += s.chi[c][g] * rows.col(Eigen::Index(s.perm[g][s.reps[b]]));
  return out;
}

// f_c(b) = (1/|G|) Σ_g χ_c(g) f(perm_g(r_b)), b < nrows: character c's part of a right side
template <class M>
M project(const M& f, const Symmetry& s, std::size_t c, std::size_t nrows) {
  M out = M::Zero(Eigen::Index(nrows), f.cols());
  const double w = 1.0 / double(s.perm.size());
  for (std::size_t g = 0; g < s.perm.size(); ++g)
    for (std::size_t b = 0; b < nrows; ++b)
      out.row(Eigen::Index(b)) += (w * s.chi[c][g]) * f.row(Eigen::Index(s.perm[g][s.reps[b]]));
  return out;
}

// the full-mesh field φ(perm_g(r_a)) = Σ_c χ_c(g) x_c(a) from the characters' solutions
template <class M>
M reconstruct(const std::vector<M>& x, const Symmetry& s, std::size_t nfull) {
  M out = M::Zero(Eigen::Index(nfull), x[0].cols());
  for (std::size_t g = 0; g < s.perm.size(); ++g)
    for (std::size_t a = 0; a < std::size_t(x[0].rows()); ++a)
      for (std::size_t c = 0; c < x.size(); ++c)
        out.row(Eigen::Index(s.perm[g][s.reps[a]])) += s.chi[c][g] * x[c].row(Eigen::Index(a));
  return out;
}

// Solves A X = B in place by LAPACK's zgetrf + zgetrs (partial pivoting, as Eigen's
// partialPivLu; measured 4.9x faster per core here, docs/benchmarks.md): A is overwritten by its
// factors, B by X. OpenBLAS runs single-threaded (set once; the panel method runs systems
// concurrently on the pool instead, which also keeps results independent of the thread count).
// Returns the factorisation's wall time [s].
double lapack_solve(MatC& A, MatC& B, const std::string& where) {
  static const bool pinned = [] {
    openblas_set_num_threads(1);
    return true;
  }();
  (void)pinned;
  const auto t0 = std::chrono::steady_clock::now();
  const lapack_int n = lapack_int(A.rows());
  std::vector<lapack_int> piv(static_cast<std::size_t>(n));
  lapack_int info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, A.data(), n, piv.data());
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (info == 0 && B.cols() > 0)
    info = LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', n, lapack_int(B.cols()), A.data(), n, piv.data(),
                          B.data(), n);
  if (info != 0)
    throw Error(where + ": panel method: the influence matrix is singular (LAPACK zgetrf/zgetrs " +
                std::to_string(info) + ")");
  return t;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

PanelResult solve_panel_method(const buoyancy::TriMesh& mesh_W, const V3& ref_W,
                               const PanelMethodOptions& o, const std::string& where) {
  if (o.omegas_rad_s.empty()) throw Error(where + ": panel method: no frequencies");
  for (std::size_t i = 0; i < o.omegas_rad_s.size(); ++i)
    if (!(o.omegas_rad_s[i] > 0.0) || !std::isfinite(o.omegas_rad_s[i]) ||
        (i && o.omegas_rad_s[i] <= o.omegas_rad_s[i - 1]))
      throw Error(where + ": panel method: frequencies must be positive and ascending");
  const std::vector<double> headings =
      o.headings_rad.empty() ? std::vector<double>{kPi} : o.headings_rad;
  const double rho = o.density_kg_m3, g = o.gravity_m_s2;

  // wetted panels: every triangle clipped at z = 0 (buoyancy/clipping.h)
  std::vector<Panel> P;
  std::vector<std::pair<V3, V3>> waterline;  // upper edges of the wetted pieces, on z = 0
  for (const auto& t : mesh_W.triangles) {
    const std::array<V3, 3> v{mesh_W.vertices[t[0]], mesh_W.vertices[t[1]], mesh_W.vertices[t[2]]};
    std::array<buoyancy::ClipTriangle, 2> pieces;
    const int np = buoyancy::clip_triangle({-v[0].z(), -v[1].z(), -v[2].z()}, pieces);
    for (int k = 0; k < np; ++k) {
      std::array<V3, 3> q;
      for (int m = 0; m < 3; ++m) {
        const auto& w = pieces[k][m].w;
        q[m] = w[0] * v[0] + w[1] * v[1] + w[2] * v[2];
        if (pieces[k][m].on_surface) q[m].z() = 0.0;
      }
      const V3 cr = (q[1] - q[0]).cross(q[2] - q[0]);
      if (cr.norm() < 1e-12 * std::max(1.0, (q[1] - q[0]).squaredNorm())) continue;
      const double zt = 1e-9 * std::max(1.0, q[0].lpNorm<Eigen::Infinity>());
      if (!(std::abs(q[0].z()) < zt && std::abs(q[1].z()) < zt && std::abs(q[2].z()) < zt))
        for (int m = 0; m < 3; ++m)
          if (std::abs(q[m].z()) < zt && std::abs(q[(m + 1) % 3].z()) < zt)
            waterline.emplace_back(q[m], q[(m + 1) % 3]);
      // split 4-way (edge midpoints) until no edge is longer than max_panel_m
      std::vector<std::array<V3, 3>> todo{q};
      while (!todo.empty()) {
        const auto t3 = todo.back();
        todo.pop_back();
        const double longest =
            std::max({(t3[1] - t3[0]).norm(), (t3[2] - t3[1]).norm(), (t3[0] - t3[2]).norm()});
        if (o.max_panel_m > 0.0 && longest > o.max_panel_m) {
          const V3 a = 0.5 * (t3[0] + t3[1]), b = 0.5 * (t3[1] + t3[2]), c = 0.5 * (t3[2] + t3[0]);
          todo.push_back({t3[0], a, c});
          todo.push_back({a, t3[1], b});
          todo.push_back({c, b, t3[2]});
          todo.push_back({a, b, c});
          continue;
        }
        P.push_back(make_panel(t3[0], t3[1], t3[2], ref_W));
      }
    }
  }
  const std::size_t Nb = P.size();  // body panels; the lid's follow them in P
  if (Nb == 0)
    throw Error(where + ": panel method: no wetted panels (the hull is not in the water)");
  // water depth: deep (≤ 0 or ∞) or a seabed at z = −h the wetted panels stay above
  if (std::isnan(o.depth_m))
    throw Error(where + ": panel method: depth_m: must be a number (≤ 0 or inf: deep water)");
  const bool finite_depth = o.depth_m > 0.0 && std::isfinite(o.depth_m);
  const double depth = finite_depth ? o.depth_m : 0.0;
  if (finite_depth) {
    double zmin = 0.0;
    for (const auto& p : P)
      for (const V3& v : p.v) zmin = std::min(zmin, v.z());
    if (zmin < -depth * (1.0 + 1e-9)) {
      char b[160];
      std::snprintf(b, sizeof b,
                    ": panel method: depth_m: the wetted hull reaches z = %.6g m, below the "
                    "seabed at depth %.6g m",
                    zmin, depth);
      throw Error(where + b);
    }
  }
  const bool pot = o.potential_formulation;
  // (a fully submerged body has no interior free surface and no irregular frequencies)
  const bool lid = o.lid && pot && !waterline.empty();
  if (lid) {
    double h = o.lid_panel_m;
    if (!(h > 0.0)) {
      // twice the median body-panel size (the hemisphere: as accurate as the median, docs/
      // physics.md "Irregular frequencies", at a third of the lid panels)
      std::vector<double> sz;
      for (const auto& p : P) sz.push_back(p.size);
      std::nth_element(sz.begin(), sz.begin() + sz.size() / 2, sz.end());
      h = 2.0 * sz[sz.size() / 2];
    }
    // a body with mirror planes gets a lid meshed on its reduced waterplane and mirrored,
    // so the lid's panels pair up too (the whole waterplane's mesh is not symmetric)
    std::vector<LidTriangle> lid_tris;
    const Symmetry bs =
        o.symmetry == PanelSymmetry::kNone ? Symmetry{} : find_symmetry(P, Nb, o.symmetry, where);
    Segments cut = bs.planes.empty() ? Segments{} : waterline;
    for (char plane : bs.planes)
      if (!cut.empty())
        cut = plane == 'y' ? cut_waterline(cut, 1, bs.y0, bs.tol)
                           : cut_waterline(cut, 0, bs.x0, bs.tol);
    if (!cut.empty()) {
      try {
        lid_tris = mesh_interior_lid(cut, h, where);
      } catch (const Error&) {
        lid_tris.clear();  // (not star-shaped when cut: the whole waterplane below)
      }
      for (char plane : bs.planes) {
        const std::size_t n = lid_tris.size();
        for (std::size_t k = 0; k < n; ++k) {
          LidTriangle t = lid_tris[k];
          for (auto& v : t) {
            if (plane == 'y') v.y() = 2.0 * bs.y0 - v.y();
            if (plane == 'x') v.x() = 2.0 * bs.x0 - v.x();
          }
          std::swap(t[1], t[2]);  // normal +z
          lid_tris.push_back(t);
        }
      }
    }
    if (lid_tris.empty()) lid_tris = mesh_interior_lid(waterline, h, where);
    for (const auto& t : lid_tris) P.push_back(make_panel(t[0], t[1], t[2], ref_W));
  }
  const std::size_t N = P.size();
  auto is_lid = [Nb](std::size_t j) { return j >= Nb; };
  if (N > 20000)
    throw Error(where + ": panel method: " + std::to_string(N) +
                " wetted panels (at most 20000: raise max_panel_m or coarsen the mesh)");

  PanelResult res;
  res.panels = Nb;
  // --- kept for the mean drift (hydro/mean_drift.h) ---
  res.ref_W = ref_W;
  res.headings_rad = headings;
  if (o.keep_potentials)
    for (std::size_t i = 0; i < Nb; ++i) res.panel_vertices.push_back(P[i].v);
  res.lid_panels = N - Nb;
  ThreadPool local(o.threads ? o.threads : 1);
  ThreadPool& pool = o.threads ? local : ThreadPool::shared();

  // mirror symmetry: the rows of the representatives only (all rows without symmetry)
  const Symmetry sym =
      find_symmetry(P, Nb, o.symmetry_reduce ? o.symmetry : PanelSymmetry::kNone, where);
  res.symmetry = sym.planes;
  const std::size_t ng = sym.perm.size(), Nr = sym.reps.size(), Nbr = sym.nb_reps;
  const std::vector<std::size_t>& rep = sym.reps;

  // Rankine parts (frequency independent): S⁰_ij = ∫_j 1/r, S¹_ij = ∫_j 1/r₁, and n_i·∇ of both
  // (row a: field panel rep[a]; column j: source panel j)
  auto t0 = std::chrono::steady_clock::now();
  // and for Green's identity the source-normal derivatives ∫_j ∂/∂n_ξ (1/r) = −n_j·∇_x∫_j 1/r,
  // ∫_j ∂/∂n_ξ (1/r₁) = −n̄_j·∇_x∫_j 1/r₁ (n̄ = (n_x, n_y, −n_z), the image's normal)
  Eigen::MatrixXd S0(Nr, N), S1(Nr, N), D0(Nr, N), D1(Nr, N);
  // finite depth: S²_ij = ∫_j 1/r₂ and its dipole D², the image in the seabed z = −h
  // (ξ'' = (ξ, η, −2h − ζ): the same form as the free-surface image, mirrored about z = −h)
  const std::size_t Nr2 = finite_depth ? Nr : 0;
  Eigen::MatrixXd S2(Nr2, finite_depth ? N : 0), D2(Nr2, finite_depth ? N : 0);
  pool.parallel_for(Nr, [&](std::size_t b, std::size_t e) {
    for (std::size_t a = b; a < e; ++a) {
      const std::size_t i = rep[a];
      for (std::size_t j = 0; j < N; ++j) {
        const Rankine ra = rankine(P[j].v, P[j].n, P[i].c);
        // image panel: vertices mirrored in z = 0; its normal from the mirrored vertex order
        const auto mv = mirrored(P[j].v);
        const V3 mn = (mv[1] - mv[0]).cross(mv[2] - mv[0]).normalized();
        const Rankine m = rankine(mv, mn, P[i].c);
        S0(a, j) = ra.S;
        S1(a, j) = m.S;
        if (pot) {
          const V3 nbar(P[j].n.x(), P[j].n.y(), -P[j].n.z());
          D0(a, j) = -P[j].n.dot(ra.grad);
          D1(a, j) = -nbar.dot(m.grad);
        } else {
          D0(a, j) = P[i].n.dot(ra.grad);
          D1(a, j) = P[i].n.dot(m.grad);
        }
        if (!finite_depth) continue;
        const auto bv = mirrored(P[j].v, -depth);
        const V3 bn = (bv[1] - bv[0]).cross(bv[2] - bv[0]).normalized();
        const Rankine sb = rankine(bv, bn, P[i].c);
        S2(a, j) = sb.S;
        D2(a, j) =
            pot ? -V3(P[j].n.x(), P[j].n.y(), -P[j].n.z()).dot(sb.grad) : P[i].n.dot(sb.grad);
      }
    }
  });
  // the seabed image's parts (0 in deep water, where they are not stored)
  auto s2 = [&](std::size_t a, std::size_t j) { return finite_depth ? S2(a, j) : 0.0; };
  auto d2 = [&](std::size_t a, std::size_t j) { return finite_depth ? D2(a, j) : 0.0; };
  res.assembly_s += seconds_since(t0);

  // boundary data: generalised normals
  Eigen::MatrixXd Nn(Nb, 6);
  Eigen::VectorXd area(Nb);
  for (std::size_t i = 0; i < Nb; ++i) {
    for (int k = 0; k < 6; ++k) Nn(i, k) = P[i].gn[k];
    area(i) = P[i].area;
  }
  const double c4 = -1.0 / (4.0 * kPi);

  // rigid-lid / zero-potential limits: real systems, G = 1/r ± 1/r₁
  // (the body panels alone: these interior problems, Dirichlet on z = 0 or a rigid lid, have no
  // eigenfrequencies)
  // In finite depth the infinite-frequency limit has the seabed's images too: G∞ = 1/r − 1/r₁ +
  // 1/r₂ + W∞ (hydro/green_function_depth.h at K = ∞), W∞ smooth, integrated over the panels as
  // the wave part is (9 points for near pairs, else the centroid); XS, XD hold S² + W∞ and their
  // dipoles (rows: the body's representatives, columns: the body panels)
  // (A(0), K = 0: G₀ = 1/r + 1/r₁ + 1/r₂ + W₀, the channel's static function, the same way)
  auto limit_extra = [&](Eigen::MatrixXd& XS, Eigen::MatrixXd& XD, double Klim) {
    const FiniteDepthGreen ginf(Klim, depth);
    const WaveKernel wk{0.0, &ginf};
    XS.resize(Nbr, Nb);
    XD.resize(Nbr, Nb);
    pool.parallel_for(Nbr, [&](std::size_t b, std::size_t e) {
      for (std::size_t a = b; a < e; ++a) {
        const std::size_t i = rep[a];
        for (std::size_t j = 0; j < Nb; ++j) {
          const bool near = (P[i].c - P[j].c).norm() < o.near_factor * P[j].size;
          cd G = 0.0;
          Eigen::Vector4cd dG = Eigen::Vector4cd::Zero();
          add_wave(wk, P[i].c, near ? P[j].q.data() : &P[j].c, near ? P[j].q.size() : 1, P[j].area,
                   G, dG);
          XS(a, j) = S2(a, j) + G.real();
          XD(a, j) = D2(a, j) + (pot ? -P[j].n.x() * dG[0].real() - P[j].n.y() * dG[1].real() +
                                           P[j].n.z() * dG[3].real()
                                     : P[i].n.x() * dG[0].real() + P[i].n.y() * dG[1].real() +
                                           P[i].n.z() * dG[2].real());
        }
      }
    });
  };
  auto limit_added_mass = [&](double sign) {
    std::vector<Eigen::MatrixXd> parts;
    const auto S0b = S0.topLeftCorner(Nbr, Nb), S1b = S1.topLeftCorner(Nbr, Nb);
    const auto D0b = D0.topLeftCorner(Nbr, Nb), D1b = D1.topLeftCorner(Nbr, Nb);
    Eigen::MatrixXd XS, XD;
    if (finite_depth) limit_extra(XS, XD, sign < 0 ? std::numeric_limits<double>::infinity() : 0.0);
    for (std::size_t c = 0; c < ng; ++c) {
      const Eigen::MatrixXd q = ng == 1 ? Nn : project(Nn, sym, c, Nbr);
      auto red = [&](const Eigen::MatrixXd& rows) {
        return ng == 1 ? rows : reduce(rows, sym, c, Nbr);
      };
      if (finite_depth) {
        // the same with the seabed's parts (A(0): only the modes without net flux are finite)
        if (pot) {
          Eigen::MatrixXd M = red(-(D0b + sign * D1b + XD));
          M.diagonal().array() += 2.0 * kPi;
          parts.push_back(M.partialPivLu().solve(-red(S0b + sign * S1b + XS) * q));
        } else {
          Eigen::MatrixXd Kr = red(c4 * (D0b + sign * D1b + XD));
          Kr.diagonal().array() += 0.5;
          const Eigen::MatrixXd sig = Kr.partialPivLu().solve(q);
          parts.push_back(red(c4 * (S0b + sign * S1b + XS)) * sig);
        }
      } else if (pot) {
        // (2π − D) φ = −S ∂φ/∂n
        Eigen::MatrixXd M = red(-(D0b + sign * D1b));
        M.diagonal().array() += 2.0 * kPi;
        parts.push_back(M.partialPivLu().solve(-red(S0b + sign * S1b) * q));
      } else {
        Eigen::MatrixXd Kr = red(c4 * (D0b + sign * D1b));
        Kr.diagonal().array() += 0.5;
        const Eigen::MatrixXd sig = Kr.partialPivLu().solve(q);
        parts.push_back(red(c4 * (S0b + sign * S1b)) * sig);
      }
    }
    const Eigen::MatrixXd phi = ng == 1 ? parts[0] : reconstruct(parts, sym, Nb);
    Matrix6d A;
    for (int k = 0; k < 6; ++k)
      for (int j = 0; j < 6; ++j)
        A(k, j) = -rho * (phi.col(j).array() * Nn.col(k).array() * area.array()).sum();
    return A;
  };
  t0 = std::chrono::steady_clock::now();
  if (o.infinite_frequency) res.added_mass_inf = limit_added_mass(-1.0);
  // (finite depth: the zero-frequency added mass of a mode with a net flux through the body,
  // Q_j = ∫ n_j dS ≠ 0 — heave — grows without bound, logarithmically, as in two dimensions:
  // the rigid lid and seabed leave the flux nowhere to go but out, and G₀'s −(2/h) ln R makes
  // φ_j carry a constant ∝ Q_j that is fixed only by G₀'s arbitrary constant; A_kj changes
  // with it by ∝ Q_k Q_j, so A_kj(0) exists iff Q_k = 0 or Q_j = 0)
  if (o.zero_frequency) {
    res.added_mass_zero = limit_added_mass(+1.0);
    for (int j = 0; j < 6; ++j)
      res.zero_frequency_flux[j] = (Nn.col(j).array() * area.array()).sum();
    res.wetted_area_m2 = area.sum();
  }
  res.solve_s += seconds_since(t0);

  const std::size_t nb = headings.size(), nw = o.omegas_rad_s.size();
  res.froude_krylov.assign(nb, std::vector<Vector6c>(nw));
  res.scattered = res.froude_krylov;
  res.haskind = res.froude_krylov;
  // rows: the representatives' (all panels without symmetry); columns: every panel
  MatC Sm(Nr, N), Km(Nr, N);
  std::atomic<std::size_t> green_evals{0};
  for (std::size_t iw = 0; iw < nw; ++iw) {
    const double w = o.omegas_rad_s[iw], K = w * w / g;
    t0 = std::chrono::steady_clock::now();
    // the wave part: deep water, or finite depth (its roots and quadrature tabulated per ω)
    std::optional<FiniteDepthGreen> fdg;
    if (finite_depth) fdg.emplace(K, depth);
    const WaveKernel wk{K, fdg ? &*fdg : nullptr};
    // one entry (row a: field panel i = rep[a], source panel j) from the wave part's G and its
    // gradient (∂x, ∂y, ∂z, ∂ζ)
    auto put = [&](std::size_t a, std::size_t i, std::size_t j, cd G, const Eigen::Vector4cd& dG) {
      if (pot) {
        // ∂G_w/∂n_ξ = −(n_x ∂_x + n_y ∂_y) G_w + n_z ∂_ζ G_w = −n̄_j·(∂x, ∂y, ∂ζ) G_w (deep
        // water: ∂ζ = ∂z, G_w depends on R and z + ζ)
        const Eigen::Vector3cd nbar(P[j].n.x(), P[j].n.y(), -P[j].n.z());
        const Eigen::Vector3cd dGs(dG[0], dG[1], dG[3]);
        Sm(a, j) = S0(a, j) + S1(a, j) + s2(a, j) + G;
        // a lid source (ζ = 0, normal +z): ∂G/∂ζ = K G there (the free-surface condition in
        // ξ), so its dipole integral is K times its source integral, exactly
        Km(a, j) =
            is_lid(j) ? -K * Sm(a, j) : cd(-(D0(a, j) + D1(a, j) + d2(a, j) - nbar.dot(dGs)));
      } else {
        Sm(a, j) = c4 * (S0(a, j) + S1(a, j) + s2(a, j) + G);
        Km(a, j) = c4 * (D0(a, j) + D1(a, j) + d2(a, j) + P[i].n.cast<cd>().dot(dG.head<3>()));
      }
    };
    // each unordered pair of representatives once (by the lower), for every group element g:
    // entry (r_a, g r_b) and its reciprocal (r_b, g r_a), which has the same horizontal
    // distance and z + ζ (g is a reflection), so a far pair costs one evaluation; without
    // symmetry this is each unordered pair (i, j) once. Rows are dealt out first/last
    // alternately so the contiguous chunks of the pool get equal work.
    // Tiles of kTile × kTile pairs keep the entries written (row-wise into column-major
    // matrices, and their reciprocals column-wise) and the Rankine parts read in cache: perf
    // put a cache miss on every entry's store without them. Every entry is computed as before.
    constexpr std::size_t kTile = 32;
    const std::size_t ntile = (Nr + kTile - 1) / kTile;
    pool.parallel_for(ntile, [&](std::size_t cb, std::size_t ce) {
      std::size_t evals = 0;
      for (std::size_t k = cb; k < ce; ++k) {
        const std::size_t ta = (k % 2 == 0) ? k / 2 : ntile - 1 - k / 2;
        for (std::size_t tb = ta; tb < ntile; ++tb)
          for (std::size_t a = ta * kTile; a < std::min(Nr, (ta + 1) * kTile); ++a)
            for (std::size_t b = std::max(a, tb * kTile); b < std::min(Nr, (tb + 1) * kTile); ++b)
              for (std::size_t gi = 0; gi < ng; ++gi) {
                const std::size_t i = rep[a], j = sym.perm[gi][rep[b]];
                const std::size_t ib = rep[b], jb = sym.perm[gi][i];  // the reciprocal entry
                const bool twin = b != a;  // (r_a, g r_a) is its own reciprocal
                const double d = (P[i].c - P[j].c).norm();
                const bool near_ij = d < o.near_factor * P[j].size;  // field i, source j
                const bool near_ji = d < o.near_factor * P[i].size;
                if (near_ij || near_ji || i == j) {
                  cd G = 0.0;
                  Eigen::Vector4cd dG = Eigen::Vector4cd::Zero();
                  add_wave(wk, P[i].c, near_ij ? P[j].q.data() : &P[j].c,
                           near_ij ? P[j].q.size() : 1, P[j].area, G, dG);
                  evals += near_ij ? P[j].q.size() : 1;
                  put(a, i, j, G, dG);
                  if (twin) {
                    G = 0.0;
                    dG.setZero();
                    add_wave(wk, P[ib].c, near_ji ? P[jb].q.data() : &P[jb].c,
                             near_ji ? P[jb].q.size() : 1, P[jb].area, G, dG);
                    evals += near_ji ? P[jb].q.size() : 1;
                    put(b, ib, jb, G, dG);
                  }
                  continue;
                }
                const double dx = P[i].c.x() - P[j].c.x(), dy = P[i].c.y() - P[j].c.y();
                const double R = std::sqrt(dx * dx + dy * dy);
                const DepthWaveGreen wg = wk.eval(R, P[i].c.z(), P[j].c.z());
                ++evals;
                Eigen::Vector4cd dG(0.0, 0.0, wg.dG_dz, wg.dG_dzeta);
                if (R > 1e-12) {
                  dG[0] = wg.dG_dR * (dx / R);
                  dG[1] = wg.dG_dR * (dy / R);
                }
                put(a, i, j, wg.G * P[j].area, dG * P[j].area);
                if (!twin) continue;
                // r_b − g r_a = g (r_b' − r_a) with r_b' = g r_b = j: the horizontal offset
                // reversed, then reflected by g; the field and source depths swap (G is
                // symmetric in z and ζ)
                dG[0] = -sym.flip[gi][0] * dG[0];
                dG[1] = -sym.flip[gi][1] * dG[1];
                std::swap(dG[2], dG[3]);
                put(b, ib, jb, wg.G * P[jb].area, dG * P[jb].area);
              }
      }
      green_evals += evals;
    });
    // free terms: 2π on the body, −4π on the lid (the doubled singularity 1/r + 1/r₁ of a
    // point on z = 0; Lee, Newman & Zhu 1996)
    for (std::size_t a = 0; a < Nr; ++a)
      Km(a, rep[a]) += pot ? (is_lid(rep[a]) ? -4.0 * kPi : 2.0 * kPi) : 0.5;
    res.assembly_s += seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    // right-hand sides: 6 radiation modes, then −∂φ_I/∂n per heading
    MatC rhs(Nb, 6 + nb);
    MatC phiI(Nb, nb);
    for (std::size_t i = 0; i < Nb; ++i) {
      for (int k = 0; k < 6; ++k) rhs(i, k) = Nn(i, k);
      const V3 x = P[i].c - ref_W;
      for (std::size_t h = 0; h < nb; ++h) {
        const double cb = std::cos(headings[h]), sb = std::sin(headings[h]);
        if (fdg) {
          // finite depth: φ_I = (i g/ω) Z(z) e^{−i k₀ (x cos β + y sin β)}, Z = cosh k₀(z+h) /
          // cosh k₀h, ∂φ_I/∂z = k₀ tanh k₀(z+h) φ_I (Dean & Dalrymple 1991, eq. 3.23)
          const double k0 = fdg->k0(), zc = P[i].c.z();
          const cd ph = cd(0.0, g / w) * fdg->vertical(zc) *
                        std::exp(cd(0.0, -k0 * (x.x() * cb + x.y() * sb)));
          const cd dn = ph * (cd(0.0, -k0 * cb) * P[i].n.x() + cd(0.0, -k0 * sb) * P[i].n.y() +
                              k0 * std::tanh(k0 * (zc + depth)) * P[i].n.z());
          phiI(i, h) = ph;
          rhs(i, 6 + h) = -dn;
          continue;
        }
        // φ_I = (i g/ω) e^{K z − i K (x cos β + y sin β)}, z of the panel (free surface 0)
        const cd e = std::exp(cd(K * P[i].c.z(), -K * (x.x() * cb + x.y() * sb)));
        const cd ph = cd(0.0, g / w) * e;
        const cd dn =
            ph * (cd(0.0, -K * cb) * P[i].n.x() + cd(0.0, -K * sb) * P[i].n.y() + K * P[i].n.z());
        phiI(i, h) = ph;
        rhs(i, 6 + h) = -dn;
      }
    }
    // source form: K σ = ∂φ/∂n, φ = S σ; Green's identity: (2π − D) φ = −S ∂φ/∂n
    // (the lid carries no flux: only the body columns of S; φ on the lid, exactly 0, is
    // dropped after the solve and its size reported). With symmetry one LU per character.
    MatC sig, phi;
    if (ng == 1) {
      // source form: K σ = rhs, φ = S σ; Green's identity: K φ = −S rhs
      MatC x = pot ? MatC(-(Sm.leftCols(Nb) * rhs)) : rhs;
      res.lu_s += lapack_solve(Km, x, where);  // (Km is assembled anew for every ω)
      if (!pot) sig = x;
      phi = pot ? x : MatC(Sm * sig);
    } else {
      std::vector<MatC> sparts(ng), pparts(ng);
      std::vector<double> lu_wall(ng, 0.0);
      // the characters' systems are independent: one per thread of the pool
      pool.parallel_for(ng, [&](std::size_t cb, std::size_t ce) {
        for (std::size_t c = cb; c < ce; ++c) {
          const MatC q = project(rhs, sym, c, Nbr);
          const MatC Sc = reduce(Sm, sym, c, Nbr);  // the body columns
          MatC Kc = reduce(Km, sym, c, Nr);
          MatC x = pot ? MatC(-(Sc * q)) : q;
          lu_wall[c] = lapack_solve(Kc, x, where);
          if (!pot) sparts[c] = x;
          pparts[c] = pot ? x : MatC(Sc * sparts[c]);
        }
      });
      for (double t : lu_wall) res.lu_s += t;  // (summed: they run concurrently)
      if (!pot) sig = reconstruct(sparts, sym, N);
      phi = reconstruct(pparts, sym, N);
    }
    if (lid) {
      const double body = phi.topRows(Nb).cwiseAbs().maxCoeff();
      const double on_lid = phi.bottomRows(N - Nb).cwiseAbs().maxCoeff();
      res.lid_potential_ratio = std::max(res.lid_potential_ratio, on_lid / body);
      phi = MatC(phi.topRows(Nb));
    }
    res.solve_s += seconds_since(t0);
    if (o.keep_potentials) res.body_potentials.push_back(phi);  // (for hydro/mean_drift.h)
    t0 = std::chrono::steady_clock::now();
    Matrix6d A, B;
    for (int k = 0; k < 6; ++k)
      for (int j = 0; j < 6; ++j) {
        cd f = 0.0;
        for (std::size_t i = 0; i < Nb; ++i) f += phi(i, j) * Nn(i, k) * area(i);
        // A − (i/ω) B = −ρ ∫ φ_j n_k dS
        A(k, j) = -rho * f.real();
        B(k, j) = rho * w * f.imag();
      }
    res.added_mass.push_back(A);
    res.damping.push_back(B);
    for (std::size_t h = 0; h < nb; ++h) {
      Vector6c fk, sc, hk;
      for (int k = 0; k < 6; ++k) {
        cd a = 0.0, s = 0.0, hs = 0.0;
        for (std::size_t i = 0; i < Nb; ++i) {
          const double an = Nn(i, k) * area(i);
          // p_I = −iωρ φ_I; X = −∫ p n
          a += cd(0.0, w * rho) * phiI(i, h) * an;
          s += cd(0.0, w * rho) * phi(i, 6 + h) * an;
          // Haskind: iωρ ∫ (φ_I n_k − φ_k ∂φ_I/∂n)
          hs += cd(0.0, w * rho) * (phiI(i, h) * an + phi(i, k) * rhs(i, 6 + h) * area(i));
        }
        fk[k] = a;
        sc[k] = s;
        hk[k] = hs;
      }
      res.froude_krylov[h][iw] = fk;
      res.scattered[h][iw] = sc;
      res.haskind[h][iw] = hk;
    }
    // far-field damping: B_jj = (ρωK/4π) ∫ |H_j(θ)|² dθ, H_j = ∫ σ_j E dS (source form) or
    // ∫ (∂φ_j/∂n E − φ_j ∂E/∂n) dS (Green's identity), E = e^{Kζ + iK(ξ cos θ + η sin θ)}
    // finite depth: E = Z(ζ) e^{i k₀(ξ cos θ + η sin θ)}, ∂E/∂ζ = k₀ tanh k₀(ζ+h) E, and the
    // radiated power through a far cylinder, with the far field −2πi C₀ H₀⁽²⁾(k₀R) of G
    // (hydro/green_function_depth.h; C₀ = c Z(z) Z(ζ)) and ∫_{−h}^0 Z² dz = I_Z, gives
    // B_jj = (ρω / 2π) c² I_Z ∫ |H_j|² dθ (deep water: c = K, I_Z = 1/2K, the formula above);
    // the group velocity is in I_Z = tanh(k₀h) c_g / (k₀ c_p), c_g/c_p = ½(1 + 2k₀h/sinh 2k₀h)
    const double kw = fdg ? fdg->k0() : K;
    double bscale = rho * w * K / (4.0 * kPi);
    if (fdg) {
      const double k0 = fdg->k0(), e2 = std::exp(-2.0 * k0 * depth);
      const double sech2 = 4.0 * e2 / ((1.0 + e2) * (1.0 + e2));
      const double c = k0 * k0 / (K + depth * k0 * k0 * sech2);
      // I_Z = (h/2 + sinh 2k₀h / 4k₀) / cosh² k₀h = (h/2) sech² + tanh(k₀h) / (2k₀)
      const double IZ = 0.5 * depth * sech2 + std::tanh(k0 * depth) / (2.0 * k0);
      bscale = rho * w / (2.0 * kPi) * c * c * IZ;
    }
    Matrix6d Bf = Matrix6d::Zero();
    const int nt = 256;
    // (E and ∂E/∂n once per panel and angle for the 6 modes; each H_j sums in the same order)
    for (int t = 0; t < nt; ++t) {
      const double th = 2.0 * kPi * t / nt, ct = std::cos(th), st = std::sin(th);
      std::array<cd, 6> H{};
      for (std::size_t i = 0; i < Nb; ++i) {
        const V3 x = P[i].c - ref_W;
        const cd E =
            fdg ? fdg->vertical(P[i].c.z()) * std::exp(cd(0.0, kw * (x.x() * ct + x.y() * st)))
                : std::exp(cd(K * P[i].c.z(), K * (x.x() * ct + x.y() * st)));
        if (pot) {
          // H = ∫ (∂φ/∂n E − φ ∂E/∂n) dS
          const double kz = fdg ? kw * std::tanh(kw * (P[i].c.z() + depth)) : K;
          const cd dE = E * cd(kz * P[i].n.z(), kw * (P[i].n.x() * ct + P[i].n.y() * st));
          for (int j = 0; j < 6; ++j) H[j] += (rhs(i, j) * E - phi(i, j) * dE) * area(i);
        } else {
          for (int j = 0; j < 6; ++j) H[j] += sig(i, j) * area(i) * E;
        }
      }
      for (int j = 0; j < 6; ++j) Bf(j, j) += std::norm(H[j]) * (2.0 * kPi / nt);
    }
    res.damping_far_field.push_back(Bf * bscale);
    res.post_s += seconds_since(t0);
  }
  res.green_evaluations = green_evals;
  return res;
}

DriftInput drift_input(const PanelResult& r, const PanelMethodOptions& o) {
  DriftInput in;
  in.depth_m = o.depth_m > 0.0 && std::isfinite(o.depth_m) ? o.depth_m : 0.0;
  in.panel_vertices = r.panel_vertices;
  in.body_potentials = r.body_potentials;
  in.ref_W = r.ref_W;
  in.omegas_rad_s = o.omegas_rad_s;
  in.headings_rad = r.headings_rad;
  in.density_kg_m3 = o.density_kg_m3;
  in.gravity_m_s2 = o.gravity_m_s2;
  return in;
}

Database panel_method(const buoyancy::Hull& hull, const PanelMethodOptions& o) {
  const std::string where = hull.source.empty() ? hull.name : hull.source;
  const buoyancy::Equilibrium eq = buoyancy::solve_equilibrium(
      hull.mesh_H, hull.mass_kg, hull.cg_H, hull.water_density_kg_m3, o.gravity_m_s2);
  const Eigen::Isometry3d pose = buoyancy::attitude_pose(eq.hydrostatics.attitude);
  buoyancy::TriMesh mesh_W = hull.mesh_H;
  for (auto& v : mesh_W.vertices) v = pose * v;
  const V3 G_W = pose * hull.cg_H;
  const bool finite_depth = o.depth_m > 0.0 && std::isfinite(o.depth_m);
  PanelMethodOptions oo = o;
  oo.density_kg_m3 = hull.water_density_kg_m3;
  oo.keep_potentials = o.mean_drift;
  const PanelResult r = solve_panel_method(mesh_W, G_W, oo, where);
  // world axes → body axes: T = diag(R_BW, R_BW)
  const Eigen::Matrix3d R_BW = pose.linear().transpose();
  Matrix6d T = Matrix6d::Zero();
  T.block<3, 3>(0, 0) = R_BW;
  T.block<3, 3>(3, 3) = R_BW;
  auto m6 = [&](const Matrix6d& m) -> Matrix6d { return T * m * T.transpose(); };
  auto v6 = [&](const Vector6c& v) -> Vector6c { return T.cast<cd>() * v; };
  Database db;
  db.method = Method::kPanelMethod;
  db.label = "panel method (" + std::to_string(r.panels) + " panels" +
             (r.lid_panels ? ", lid " + std::to_string(r.lid_panels) : std::string(", no lid")) +
             ")";
  if (o.lid && !o.potential_formulation)
    db.warnings.push_back(where +
                          ": panel method: the irregular-frequency lid needs the potential "
                          "formulation; solved without it");
  db.source = where;
  if (finite_depth) db.depth_m = o.depth_m;
  db.density_kg_m3 = hull.water_density_kg_m3;
  db.gravity_m_s2 = o.gravity_m_s2;
  db.omegas_rad_s = o.omegas_rad_s;
  db.excitation_omegas_rad_s = o.omegas_rad_s;
  db.headings_rad = o.headings_rad.empty() ? std::vector<double>{kPi} : o.headings_rad;
  SpeedData sd;
  for (std::size_t i = 0; i < r.added_mass.size(); ++i) {
    sd.added_mass.push_back(m6(r.added_mass[i]));
    sd.damping.push_back(m6(r.damping[i]));
  }
  sd.added_mass_inf = m6(r.added_mass_inf);
  if (o.zero_frequency) {
    sd.has_added_mass_zero = true;
    sd.added_mass_zero = m6(r.added_mass_zero);
  }
  if (o.zero_frequency && finite_depth) {
    // A(0)_kj exists iff mode k or mode j has no net flux through the body (hydro/panel_method.h):
    // the fluxes in body axes, zero to 1e-8 of the wetted area (× its square root for moments)
    const Vector6d Q = T * r.zero_frequency_flux;
    const double wet = r.wetted_area_m2;
    static const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    std::array<bool, 6> flux{};
    std::string modes;
    for (int j = 0; j < 6; ++j) {
      flux[j] = std::abs(Q[j]) > 1e-8 * wet * (j >= 3 ? std::sqrt(wet) : 1.0);
      if (flux[j]) modes += (modes.empty() ? "" : ", ") + std::string(names[j]);
    }
    for (int k = 0; k < 6; ++k)
      for (int j = 0; j < 6; ++j)
        if (flux[k] && flux[j]) {
          sd.added_mass_zero(k, j) = 0.0;
          sd.added_mass_zero_undefined.push_back({k, j});
        }
    if (!modes.empty())
      db.warnings.push_back(where +
                            ": panel method: A(0) in finite depth: the entries whose two modes "
                            "are both among {" +
                            modes +
                            "} do not exist (a net flux through the waterplane: they grow like "
                            "ln(1/ω)); the others are computed");
  }
  for (std::size_t h = 0; h < r.froude_krylov.size(); ++h) {
    std::vector<Vector6c> fk, sc;
    for (std::size_t i = 0; i < r.froude_krylov[h].size(); ++i) {
      fk.push_back(v6(r.froude_krylov[h][i]));
      sc.push_back(v6(r.scattered[h][i]));
    }
    sd.froude_krylov.push_back(fk);
    sd.scattered.push_back(sc);
  }
  // --- mean drift (hydro/mean_drift.h): free with the hull's M (body → world axes) and the
  // hydrostatic stiffness of the same wetted panels, both about G; and fixed ---
  if (o.mean_drift) {
    MeanDriftOptions md;
    md.has_mass = true;
    md.mass = T.transpose() * hull.mass_matrix() * T;
    md.stiffness = eq.hydrostatics.stiffness;
    const MeanDrift drift = mean_drift(drift_input(r, oo), md, where);
    auto tab = [&](const std::vector<std::vector<Vector6d>>& in) {
      std::vector<std::vector<Vector6d>> out = in;
      for (auto& row : out)
        for (auto& f : row) f = T * f;
      return out;
    };
    sd.drift_far_field = tab(drift.free.far_field);
    sd.drift_near_field = tab(drift.free.near_field);
    sd.drift_far_field_fixed = tab(drift.fixed.far_field);
    sd.drift_near_field_fixed = tab(drift.fixed.near_field);
  }
  db.speeds.push_back(sd);
  db.has_hydrostatic_stiffness = true;
  db.hydrostatic_stiffness = m6(eq.hydrostatics.stiffness);
  if (!o.infinite_frequency) db.warnings.push_back("A(inf) not computed");
  // negative diagonal damping is unphysical: an irregular frequency of the interior problem
  // (without the lid), where the database is wrong and a time domain fed with it may be unstable
  for (int j = 0; j < 6; ++j) {
    double scale = 0.0;
    for (const auto& b : sd.damping) scale = std::max(scale, std::abs(b(j, j)));
    std::string at;
    for (std::size_t i = 0; i < sd.damping.size(); ++i)
      if (sd.damping[i](j, j) < -1e-3 * scale) {
        char w[32];
        std::snprintf(w, sizeof w, "%s%.3g", at.empty() ? "" : ", ", db.omegas_rad_s[i]);
        at += w;
      }
    if (!at.empty())
      db.warnings.push_back(where + ": panel method: negative radiation damping B" +
                            std::to_string(j + 1) + std::to_string(j + 1) + " at ω = " + at +
                            " rad/s: " +
                            (r.lid_panels ? std::string("unphysical (the lid did not remove it: "
                                                        "refine the mesh)")
                                          : std::string("an irregular frequency (no lid; set "
                                                        "\"lid\": true)")) +
                            "; the database is not physical near it");
  }
  validate(db, where + ": panel method");
  return db;
}

}  // namespace seaway::hydro
