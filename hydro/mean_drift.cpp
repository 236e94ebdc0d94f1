// Mean drift forces from the panel method's potentials (hydro/mean_drift.h: formulas, sources).
#include "hydro/mean_drift.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "hydro/green_function_depth.h"
#include "ocean/dispersion.h"

namespace seaway::hydro {
namespace {

using cd = std::complex<double>;
using V3 = Eigen::Vector3d;
using V3c = Eigen::Vector3cd;
constexpr double kPi = std::numbers::pi;

struct Geo {
  std::vector<V3> c, n;
  std::vector<double> area;
  std::vector<std::array<double, 6>> gn;  // generalised normal about ref
  std::vector<std::array<V3, 9>> q;       // centroids of the 3×3 sub-triangles (weight 1/9)
  // tangential least-squares gradient: ∇_t φ_i = Σ_j w_ij (φ_j − φ_i)
  std::vector<std::vector<std::pair<std::size_t, V3>>> grad;
  // waterline segments: panel, midpoint, length
  struct Wl {
    std::size_t panel;
    V3 mid;
    double len;
  };
  std::vector<Wl> wl;
  // the displaced volume, its centroid and the waterplane's moments, r = x − ref (term V)
  double vol = 0.0;
  V3 rB = V3::Zero();
  double wa = 0.0, wx = 0.0, wy = 0.0, wxx = 0.0, wyy = 0.0, wxy = 0.0;
};

Geo geometry(const DriftInput& r) {
  Geo g;
  const std::size_t N = r.panel_vertices.size();
  for (const auto& v : r.panel_vertices) {
    const V3 cr = (v[1] - v[0]).cross(v[2] - v[0]);
    const V3 c = (v[0] + v[1] + v[2]) / 3.0, n = cr.normalized();
    g.c.push_back(c);
    g.n.push_back(n);
    g.area.push_back(0.5 * cr.norm());
    const V3 m = (c - r.ref_W).cross(n);
    g.gn.push_back({n.x(), n.y(), n.z(), m.x(), m.y(), m.z()});
    std::array<V3, 9> q;
    int k = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; a + b < 3; ++b) {
        q[k++] =
            v[0] + (a + 1.0 / 3.0) / 3.0 * (v[1] - v[0]) + (b + 1.0 / 3.0) / 3.0 * (v[2] - v[0]);
        if (a + b < 2)
          q[k++] =
              v[0] + (a + 2.0 / 3.0) / 3.0 * (v[1] - v[0]) + (b + 2.0 / 3.0) / 3.0 * (v[2] - v[0]);
      }
    g.q.push_back(q);
  }
  // neighbours: the 8 nearest centroids whose normals are within 72° (n·n_i > 0.3), weight
  // 1/d²; linear fit φ_j − φ_i = ∇_t φ · t_j with t_j the tangential part of c_j − c_i
  g.grad.resize(N);
  std::vector<std::pair<double, std::size_t>> d(N);
  for (std::size_t i = 0; i < N; ++i) {
    for (std::size_t j = 0; j < N; ++j) d[j] = {(g.c[j] - g.c[i]).squaredNorm(), j};
    const std::size_t k = std::min<std::size_t>(N, 24);
    std::partial_sort(d.begin(), d.begin() + k, d.end());
    // tangent basis
    const V3 a = std::abs(g.n[i].x()) < 0.9 ? V3::UnitX() : V3::UnitY();
    const V3 t1 = (a - a.dot(g.n[i]) * g.n[i]).normalized(), t2 = g.n[i].cross(t1);
    std::vector<std::size_t> idx;
    std::vector<Eigen::Vector2d> tv;
    std::vector<double> w;
    for (std::size_t m = 0; m < k && idx.size() < 8; ++m) {
      const std::size_t j = d[m].second;
      if (j == i || g.n[j].dot(g.n[i]) < 0.3) continue;
      const V3 e = g.c[j] - g.c[i];
      idx.push_back(j);
      tv.emplace_back(e.dot(t1), e.dot(t2));
      w.push_back(1.0 / d[m].first);
    }
    Eigen::Matrix2d AtA = Eigen::Matrix2d::Zero();
    for (std::size_t m = 0; m < idx.size(); ++m) AtA += w[m] * tv[m] * tv[m].transpose();
    if (idx.size() < 2 || std::abs(AtA.determinant()) < 1e-12 * AtA.squaredNorm()) continue;
    const Eigen::Matrix2d inv = AtA.inverse();
    for (std::size_t m = 0; m < idx.size(); ++m) {
      const Eigen::Vector2d c2 = inv * (w[m] * tv[m]);
      g.grad[i].push_back({idx[m], c2.x() * t1 + c2.y() * t2});
    }
  }
  // volume, centroid and waterplane moments by the divergence theorem over the wetted panels
  // closed by the waterplane W (z = 0, outward normal +ẑ): V = ∫_S z n_z dS, ∫_V r dV =
  // ∫_S (r_x z, r_y z, z²/2 − z_ref z) n_z dS, and ∫_W g(x, y) dA = −∫_S g n_z dS (the field
  // (0, 0, g) has no divergence); integrands of degree ≤ 2, so the edge-midpoint rule is exact
  // on a flat triangle
  {
    V3 first = V3::Zero();
    for (std::size_t i = 0; i < N; ++i) {
      const auto& v = r.panel_vertices[i];
      const double w = g.area[i] / 3.0 * g.n[i].z();
      for (int m = 0; m < 3; ++m) {
        const V3 x = 0.5 * (v[m] + v[(m + 1) % 3]), rr = x - r.ref_W;
        g.vol += w * x.z();
        first += w * V3(rr.x() * x.z(), rr.y() * x.z(), 0.5 * x.z() * x.z() - r.ref_W.z() * x.z());
        g.wa -= w;
        g.wx -= w * rr.x();
        g.wy -= w * rr.y();
        g.wxx -= w * rr.x() * rr.x();
        g.wyy -= w * rr.y() * rr.y();
        g.wxy -= w * rr.x() * rr.y();
      }
    }
    if (g.vol > 0.0) g.rB = first / g.vol;
  }
  // waterline: panel edges with both ends on z = 0
  for (std::size_t i = 0; i < N; ++i) {
    const auto& v = r.panel_vertices[i];
    const double zt = 1e-9 * std::max(1.0, v[0].lpNorm<Eigen::Infinity>());
    for (int m = 0; m < 3; ++m) {
      const V3 &p = v[m], &q = v[(m + 1) % 3];
      if (std::abs(p.z()) < zt && std::abs(q.z()) < zt)
        g.wl.push_back({i, 0.5 * (p + q), (q - p).norm()});
    }
  }
  return g;
}

// a × b for complex vectors, unconjugated: Eigen's cross() conjugates its result for complex
// scalars (Eigen/src/Geometry/OrthoMethods.h: (a + ib) × (c + id) = (a×c − b×d) − i(a×d + b×c)),
// which turned the rotation's displacement α × (x − x_ref) into its conjugate.
V3c cross_c(const V3c& a, const V3c& b) {
  return V3c(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
             a.x() * b.y() - a.y() * b.x());
}

// Pinkster's term V (hydro/mean_drift.h; docs/physics.md "Pinkster's term V"): the mean
// hydrostatic wrench of the second-order rotation ½Ω² for rotation amplitudes al, about the
// reference point, world axes
Vector6d term_v(const Geo& g, const V3c& al, double rho, double grav, double zref) {
  Eigen::Matrix3d S;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) S(i, j) = 0.5 * (al[i] * std::conj(al[j])).real();
  const Eigen::Matrix3d Q = 0.5 * (S - S.trace() * Eigen::Matrix3d::Identity());
  const V3 b = Q.row(2).transpose();  // ∇(Q r)₃ (= Q ẑ, Q symmetric)
  // ∫_W (Q r)₃ dA, ∫_W (Q r)₃ r_x dA, ∫_W (Q r)₃ r_y dA with r_z = −z_ref on W
  const double rz = -zref;
  const double f0 = b.x() * g.wx + b.y() * g.wy + b.z() * rz * g.wa;
  const double fx = b.x() * g.wxx + b.y() * g.wxy + b.z() * rz * g.wx;
  const double fy = b.x() * g.wxy + b.y() * g.wyy + b.z() * rz * g.wy;
  const double rg = rho * grav;
  const V3 M0 = rg * g.vol * g.rB.cross(V3::UnitZ());
  Vector6d out = Vector6d::Zero();
  out[2] = -rg * f0;
  out.tail<3>() = rg * g.vol * g.rB.cross(b) - rg * V3(fy, -fx, 0.0) - Q * M0;
  return out;
}

// the tangential gradient of the panel values φ at panel i
V3c tangential_gradient(const Geo& g, const Eigen::VectorXcd& phi, std::size_t i) {
  V3c out = V3c::Zero();
  for (const auto& [j, w] : g.grad[i]) out += (phi(j) - phi(i)) * w.cast<cd>();
  return out;
}

}  // namespace

MeanDrift mean_drift(const DriftInput& r, const MeanDriftOptions& d, const std::string& where) {
  const std::size_t nw = r.omegas_rad_s.size(), nb = r.headings_rad.size();
  if (nw == 0 || r.body_potentials.size() != nw || r.panel_vertices.empty())
    throw Error(where + ": mean drift: the panel method kept no potentials (keep_potentials)");
  const double rho = r.density_kg_m3, g = r.gravity_m_s2;
  const Geo geo = geometry(r);
  const std::size_t Nb = geo.c.size();
  const int nt = std::max(16, d.far_field_angles);
  MeanDrift out;
  auto init = [&](DriftTable& t) {
    t.far_field.assign(nb, std::vector<Vector6d>(nw, Vector6d::Zero()));
    t.far_field_conserving = t.far_field;
    if (d.near_field) t.near_field = t.near_field_rotation = t.far_field;
    t.energy_residual.assign(nb, std::vector<double>(nw, 0.0));
    t.motions.assign(nb, std::vector<Vector6c>(nw, Vector6c::Zero()));
  };
  init(out.fixed);
  if (d.has_mass) init(out.free);
  const bool prescribed = !d.prescribed_motions.empty();
  if (prescribed) {
    bool ok = d.has_mass && d.prescribed_motions.size() == nb;
    for (const auto& row : d.prescribed_motions) ok = ok && row.size() == nw;
    if (!ok)
      throw Error(where +
                  ": mean drift: prescribed_motions: needs has_mass (the stiffness) and one "
                  "motion per heading and frequency");
  }
  if (!d.incident_wave && !prescribed)
    throw Error(where + ": mean drift: incident_wave off needs prescribed_motions");
  const double inc = d.incident_wave ? 1.0 : 0.0;

  // finite depth h: the propagating wavenumber k₀ (k₀ tanh k₀h = K) and the vertical
  // eigenfunction Z(z) = cosh k₀(z+h)/cosh k₀h with ∂_z Z = k₀ tanh k₀(z+h) Z (hydro/mean_drift.h)
  const bool fd = r.depth_m > 0.0 && std::isfinite(r.depth_m);
  const double hd = fd ? r.depth_m : 0.0;
  for (std::size_t iw = 0; iw < nw; ++iw) {
    const double w = r.omegas_rad_s[iw], K = w * w / g;
    const double kw = fd ? ocean::wavenumber(w, hd, g) : K;                   // k₀ (deep: K)
    auto vert = [&](double z) { return vertical_eigenfunction(kw, hd, z); };  // Z(z)
    auto tz = [&](double z) { return std::tanh(kw * (z + hd)); };
    // E(q) or e^{−iK…} at a point: deep e^{Kz + i phase}, finite Z(z) e^{i k₀-phase}
    auto wave = [&](double z, double phase) {
      return fd ? vert(z) * std::exp(cd(0.0, kw * phase)) : std::exp(cd(K * z, K * phase));
    };
    const Eigen::MatrixXcd& phi = r.body_potentials[iw];
    // The Kochin function H(θ) = ∫ (∂φ_D/∂n E − φ_D ∂E/∂n) dS panel by panel with the 9-point
    // rule (the centroids q of the 3×3 sub-triangles): K × panel size reaches 1 at the waterline,
    // where φ_D, ∂φ_D/∂n and E all vary like e^{Kz} across a panel, so the centroid value of φ
    // or ∂φ/∂n times the panel mean of E misses the panel mean of the product by
    // ≈ (Kh)²/12 (−8 % at Kh = 1): that error was the far field's (−12.7 % at ka 2 on 504
    // panels). Here φ_D is linear on the panel, φ_D(c) + ∇_t φ_D · (q − c) (the near field's
    // least-squares gradient), and ∂φ_D/∂n is the exact boundary condition at q:
    // −∂φ_I/∂n(q) + Σ_j iωξ_j n_j(q). Per θ and panel the moments e0 = mean E(q), e1 = mean
    // (q − c) E(q); the incident part −∫ ∂φ_I/∂n E dS exactly at every q, per heading.
    const double dth = 2.0 * kPi / nt;
    std::vector<cd> twiddle(nt);  // e^{i 2π k / nt}
    for (int k = 0; k < nt; ++k) twiddle[k] = std::exp(cd(0.0, dth * k));
    Eigen::MatrixXcd E0(nt, Nb), Hinc(nt, nb);
    std::vector<V3c> E1(std::size_t(nt) * Nb);
    // finite depth: ∂E/∂ζ = k₀ tanh k₀(ζ+h) E varies across a panel: the moments of t E too
    Eigen::MatrixXcd E0t(fd ? nt : 0, fd ? Nb : 0);
    std::vector<V3c> E1t(fd ? std::size_t(nt) * Nb : 0);
    // the incident normal derivative at the quadrature points × area / 9, per heading
    Eigen::MatrixXcd Dq(9 * Nb, nb);
    for (std::size_t h = 0; h < nb; ++h) {
      const double cb = std::cos(r.headings_rad[h]), sb = std::sin(r.headings_rad[h]);
      for (std::size_t i = 0; i < Nb; ++i) {
        const cd kn = cd(K * geo.n[i].z(), -K * (geo.n[i].x() * cb + geo.n[i].y() * sb));
        for (int k = 0; k < 9; ++k) {
          const V3& q = geo.q[i][k];
          const V3 x = q - r.ref_W;
          if (fd) {
            const cd knq =
                cd(kw * tz(q.z()) * geo.n[i].z(), -kw * (geo.n[i].x() * cb + geo.n[i].y() * sb));
            Dq(9 * i + k, h) = inc * cd(0.0, g / w) * wave(q.z(), -(x.x() * cb + x.y() * sb)) *
                               knq * geo.area[i] / 9.0;
            continue;
          }
          Dq(9 * i + k, h) = inc * cd(0.0, g / w) *
                             std::exp(cd(K * q.z(), -K * (x.x() * cb + x.y() * sb))) * kn *
                             geo.area[i] / 9.0;
        }
      }
    }
    {
      Eigen::RowVectorXcd eq(9 * Nb);
      for (int t = 0; t < nt; ++t) {
        const double th = dth * t, ct = std::cos(th), st = std::sin(th);
        for (std::size_t i = 0; i < Nb; ++i) {
          cd e0 = 0.0, e0t = 0.0;
          V3c e1 = V3c::Zero(), e1t = V3c::Zero();
          for (int k = 0; k < 9; ++k) {
            const V3& q = geo.q[i][k];
            const V3 x = q - r.ref_W;
            const cd e = wave(q.z(), x.x() * ct + x.y() * st);
            eq(9 * i + k) = e;
            e0 += e;
            e1 += e * (q - geo.c[i]).cast<cd>();
            if (fd) {
              const double tq = tz(q.z());
              e0t += tq * e;
              e1t += tq * e * (q - geo.c[i]).cast<cd>();
            }
          }
          E0(t, i) = e0 / 9.0;
          E1[std::size_t(t) * Nb + i] = e1 / 9.0;
          if (fd) {
            E0t(t, i) = e0t / 9.0;
            E1t[std::size_t(t) * Nb + i] = e1t / 9.0;
          }
        }
        Hinc.row(t) = eq * Dq;
      }
    }
    // radiation coefficients from the potentials: A − (i/ω) B = −ρ ∫ φ_j n_k dS
    Eigen::Matrix<cd, 6, 6> Z = Eigen::Matrix<cd, 6, 6>::Zero();  // −ω²A + iωB
    for (int k = 0; k < 6; ++k)
      for (int j = 0; j < 6; ++j) {
        cd f = 0.0;
        for (std::size_t i = 0; i < Nb; ++i) f += phi(i, j) * geo.gn[i][k] * geo.area[i];
        // −ω²(A − iB/ω) = −ω² (−ρ f)
        Z(k, j) = w * w * rho * f;
      }
    for (std::size_t h = 0; h < nb; ++h) {
      const double beta = r.headings_rad[h], cb = std::cos(beta), sb = std::sin(beta);
      // incident potential, its gradient and normal derivative at the centroids
      Eigen::VectorXcd phiI(Nb), dnI(Nb);
      std::vector<V3c> gradI(Nb);
      for (std::size_t i = 0; i < Nb; ++i) {
        const V3 x = geo.c[i] - r.ref_W;
        const cd p = inc * cd(0.0, g / w) * wave(geo.c[i].z(), -(x.x() * cb + x.y() * sb));
        phiI(i) = p;
        gradI[i] = p * V3c(cd(0.0, -kw * cb), cd(0.0, -kw * sb), fd ? kw * tz(geo.c[i].z()) : K);
        dnI(i) = geo.n[i].cast<cd>().dot(gradI[i]);  // (Eigen's dot conjugates its first)
      }
      // excitation X = −∫ p n dS = iωρ ∫ (φ_I + φ_S) n dS
      Vector6c X;
      for (int k = 0; k < 6; ++k) {
        cd s = 0.0;
        for (std::size_t i = 0; i < Nb; ++i)
          s += (phiI(i) + inc * phi(i, 6 + h)) * geo.gn[i][k] * geo.area[i];
        X[k] = cd(0.0, w * rho) * s;
      }
      for (int cond = 0; cond < (d.has_mass ? 2 : 1); ++cond) {
        DriftTable& T = cond == 0 ? out.fixed : out.free;
        Vector6c xi = Vector6c::Zero();
        if (cond == 1 && prescribed) {
          xi = d.prescribed_motions[h][iw];
        } else if (cond == 1) {
          const Eigen::Matrix<cd, 6, 6> Asys =
              -w * w * d.mass.cast<cd>() + Z + d.stiffness.cast<cd>();
          xi = Asys.partialPivLu().solve(X);
        }
        T.motions[h][iw] = xi;
        // disturbance potential and its normal derivative
        Eigen::VectorXcd phD = inc * phi.col(6 + h);
        Eigen::VectorXcd dnD = -dnI;
        for (int j = 0; j < 6; ++j) {
          const cd u = cd(0.0, w) * xi[j];
          phD += u * phi.col(j);
          for (std::size_t i = 0; i < Nb; ++i) dnD(i) += u * geo.gn[i][j];
        }
        // --- far field (Maruo 1960, Newman 1967) ---
        // finite depth: G's far field −2πi c Z(z) Z(ζ) H₀⁽²⁾(k₀R) (hydro/green_function_depth.h)
        // gives f = (ω/g) c / √(2πk₀) e^{iπ/4} H (deep: c = k₀ = K)
        double cfd = K;
        if (fd) {
          const double e2 = std::exp(-2.0 * kw * hd), sech2 = 4.0 * e2 / ((1.0 + e2) * (1.0 + e2));
          cfd = kw * kw / (K + hd * kw * kw * sech2);
        }
        const cd ff = fd ? (w / g) * cfd / std::sqrt(2.0 * kPi * kw) * std::exp(cd(0.0, kPi / 4))
                         : (w / g) * std::sqrt(K / (2.0 * kPi)) * std::exp(cd(0.0, kPi / 4));
        // per panel: the normal velocity of the motion at the centroid and of the rotation
        // across the panel, and the tangential gradient of φ_D
        std::vector<cd> un(Nb);
        std::vector<V3c> grad(Nb);
        const V3c urot = cd(0.0, w) * V3c(xi[3], xi[4], xi[5]);
        for (std::size_t i = 0; i < Nb; ++i) {
          cd s = 0.0;
          for (int j = 0; j < 6; ++j) s += cd(0.0, w) * xi[j] * geo.gn[i][j];
          un[i] = s;
          grad[i] = tangential_gradient(geo, phD, i);
        }
        // the panel sum of H at one direction from the moments e0, e1 (the incident part apart)
        auto kochin = [&](double ct, double st, std::size_t i, const cd& e0, const V3c& e1,
                          const cd& e0t, const V3c& e1t) {
          const V3 n = geo.n[i];
          const cd kap = cd(K * n.z(), K * (n.x() * ct + n.y() * st));
          // Σ u_rot · ((q − c) × n) E(q) / 9 = u_rot · (e1 × n)
          const V3c e1n(e1.y() * n.z() - e1.z() * n.y(), e1.z() * n.x() - e1.x() * n.z(),
                        e1.x() * n.y() - e1.y() * n.x());
          const cd dn = un[i] * e0 + urot.cwiseProduct(e1n).sum();
          const cd ph = phD(i) * e0 + grad[i].cwiseProduct(e1).sum();
          if (fd) {  // ∂E/∂n = (k₀ t(ζ) n_z + i k₀ n_h · (cos θ, sin θ)) E
            const cd pht = phD(i) * e0t + grad[i].cwiseProduct(e1t).sum();
            return (dn - cd(0.0, kw * (n.x() * ct + n.y() * st)) * ph - kw * n.z() * pht) *
                   geo.area[i];
          }
          return (dn - kap * ph) * geo.area[i];
        };
        Eigen::VectorXcd f(nt), fp(nt);
        for (int t = 0; t < nt; ++t) {
          const double th = dth * t, ct = std::cos(th), st = std::sin(th);
          cd H = -Hinc(t, h);
          for (std::size_t i = 0; i < Nb; ++i)
            H += fd ? kochin(ct, st, i, E0(t, i), E1[std::size_t(t) * Nb + i], E0t(t, i),
                             E1t[std::size_t(t) * Nb + i])
                    : kochin(ct, st, i, E0(t, i), E1[std::size_t(t) * Nb + i], 0.0, V3c::Zero());
          f(t) = ff * H;
        }
        // f(β) the same sums at θ = β; f′ (for the yaw moment) by differentiating the
        // trigonometric interpolant of f on the θ grid (f is smooth and periodic; its harmonics
        // reach about K × the body's radius, far below nt/2)
        cd Hb = 0.0;
        for (std::size_t i = 0; i < Nb; ++i) {
          cd e0 = 0.0, ei = 0.0, e0t = 0.0;
          V3c e1 = V3c::Zero(), e1t = V3c::Zero();
          for (int k = 0; k < 9; ++k) {
            const V3& qp = geo.q[i][k];
            const V3 x = qp - r.ref_W;
            const cd eq = wave(qp.z(), x.x() * cb + x.y() * sb);
            e0 += eq / 9.0;
            e1 += eq * (qp - geo.c[i]).cast<cd>() / 9.0;
            ei += eq * Dq(9 * i + k, h);
            if (fd) {
              const double tq = tz(qp.z());
              e0t += tq * eq / 9.0;
              e1t += tq * eq * (qp - geo.c[i]).cast<cd>() / 9.0;
            }
          }
          Hb += kochin(cb, sb, i, e0, e1, e0t, e1t) - ei;
        }
        // c_m = (1/nt) Σ_t f_t e^{−imθ_t}, m = 0 … nt−1 (m > nt/2 stands for m − nt), and
        // f′(θ) = Σ_m i m c_m e^{imθ} (the Nyquist term, which has no derivative, left out);
        // on the grid e^{±imθ_t} is the table entry (m t) mod nt
        Eigen::VectorXcd cm(nt);
        for (int m = 0; m < nt; ++m) {
          cd s = 0.0;
          for (int t = 0; t < nt; ++t) s += f(t) * std::conj(twiddle[(m * t) % nt]);
          cm(m) = s / double(nt);
        }
        auto mode = [&](int m) { return 2 * m < nt ? m : m - nt; };
        for (int t = 0; t < nt; ++t) {
          cd s = 0.0;
          for (int m = 1; m < nt; ++m)
            if (2 * m != nt) s += cd(0.0, mode(m)) * cm(m) * twiddle[(m * t) % nt];
          fp(t) = s;
        }
        cd fbp = 0.0;
        for (int m = 1; m < nt; ++m)
          if (2 * m != nt) fbp += cd(0.0, mode(m)) * cm(m) * std::exp(cd(0.0, mode(m) * beta));
        const cd fb = ff * Hb;
        double I2 = 0.0, I2c = 0.0, I2s = 0.0, Im = 0.0;
        for (int t = 0; t < nt; ++t) {
          const double th = dth * t, a2 = std::norm(f(t));
          I2 += a2 * dth;
          I2c += a2 * std::cos(th) * dth;
          I2s += a2 * std::sin(th) * dth;
          Im += (fp(t) * std::conj(f(t))).imag() * dth;
        }
        const cd em = std::exp(cd(0.0, -kPi / 4));
        const double cross = 2.0 * std::sqrt(2.0 * kPi / kw) * (em * fb).real();
        // finite depth: every momentum flux × γ = 1 + 2k₀h/sinh 2k₀h = 2c_g/c_p (the depth
        // integral of the flux of waves with the vertical structure Z; docs/physics.md "Mean
        // drift in finite depth"), K → k₀ in the stationary-phase factors; deep: γ = 1
        const double gam =
            fd ? 1.0 + (2.0 * kw * hd > 700.0 ? 0.0 : 2.0 * kw * hd / std::sinh(2.0 * kw * hd))
               : 1.0;
        const double rg = gam * rho * g;
        Vector6d F = Vector6d::Zero();
        F[0] = -(rg / 4.0) * (I2c + cb * cross);
        F[1] = -(rg / 4.0) * (I2s + sb * cross);
        F[5] = (rg / kw) *
               (0.25 * Im - 0.5 * std::sqrt(2.0 * kPi / kw) * (cd(0.0, 1.0) * em * fbp).real());
        T.far_field[h][iw] = F;
        F[0] = (rg / 4.0) * (cb * I2 - I2c);
        F[1] = (rg / 4.0) * (sb * I2 - I2s);
        T.far_field_conserving[h][iw] = F;
        T.energy_residual[h][iw] = I2 > 0 ? std::abs(I2 + cross) / I2 : 0.0;

        // --- near field (Pinkster 1980) ---
        if (!d.near_field) continue;
        const V3c xt(xi[0], xi[1], xi[2]), al(xi[3], xi[4], xi[5]);
        Vector6d Fn = Vector6d::Zero();
        auto add = [&](const V3& x, const V3& force) {
          Fn.head<3>() += force;
          Fn.tail<3>() += (x - r.ref_W).cross(force);
        };
        std::vector<V3c> gradD(Nb);
        for (std::size_t i = 0; i < Nb; ++i) {
          gradD[i] = tangential_gradient(geo, phD, i) + dnD(i) * geo.n[i].cast<cd>();
          const V3c gp = gradI[i] + gradD[i];
          const double q2 = gp.squaredNorm();
          // II: ¼ρ |∇φ|² n
          add(geo.c[i], 0.25 * rho * q2 * geo.area[i] * geo.n[i]);
          // III: ½ρ Re{X · conj(iω∇φ)} n
          const V3c Xd = xt + cross_c(al, (geo.c[i] - r.ref_W).cast<cd>());
          // (Eigen: a.dot(b) = Σ conj(a_k) b_k, so conj(xg) = Σ X_k conj(iω∇φ_k))
          const cd xg = Xd.dot(cd(0.0, w) * gp);
          add(geo.c[i], 0.5 * rho * std::conj(xg).real() * geo.area[i] * geo.n[i]);
        }
        // I: −¼ρg |ζ_r|² n/|n_h| on the waterline, φ extrapolated to the segment midpoint
        for (const auto& s : geo.wl) {
          const std::size_t i = s.panel;
          const V3 x = s.mid - r.ref_W;
          const cd pI = inc * cd(0.0, g / w) * wave(s.mid.z(), -(x.x() * cb + x.y() * sb));
          const cd pD = phD(i) + (s.mid - geo.c[i]).cast<cd>().dot(gradD[i]);
          const cd zeta = cd(0.0, -w / g) * (pI + pD);
          const cd X3 = xt.z() + cross_c(al, x.cast<cd>()).z();
          const V3 nh(geo.n[i].x(), geo.n[i].y(), 0.0);
          if (nh.norm() < 1e-9) continue;
          add(s.mid, -0.25 * rho * g * std::norm(zeta - X3) * s.len * geo.n[i] / nh.norm());
        }
        // IV: ½ Re{α × conj(W⁽¹⁾)}, W⁽¹⁾ = −ω² M ξ (prescribed motions: the pressure's first-
        // order wrench X − Z ξ − C ξ, which the equation of motion makes −ω² M ξ)
        if (cond == 1) {
          const Vector6c W1 = prescribed ? Vector6c(X - Z * xi - d.stiffness.cast<cd>() * xi)
                                         : Vector6c(-w * w * d.mass.cast<cd>() * xi);
          const V3c F1 = W1.head<3>(), M1 = W1.tail<3>();
          Fn.head<3>() += 0.5 * cross_c(al, F1.conjugate()).real();
          Fn.tail<3>() += 0.5 * cross_c(al, M1.conjugate()).real();
          // V: the second-order rotation's hydrostatic wrench (heave, roll, pitch)
          if (d.second_order_rotation) {
            const Vector6d Fv = term_v(geo, al, rho, g, r.ref_W.z());
            T.near_field_rotation[h][iw] = Fv;
            Fn += Fv;
          }
        }
        T.near_field[h][iw] = Fn;
      }
    }
  }
  return out;
}

}  // namespace seaway::hydro
