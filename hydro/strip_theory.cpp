#include "hydro/strip_theory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>

#include "buoyancy/clipping.h"
#include "core/error.h"
#include "hydro/hull_sections.h"
#include "hydro/roll_damping.h"
#include "hydro/section_solver.h"

namespace seaway::hydro {

namespace {
using cd = std::complex<double>;
using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;
const cd kI(0.0, 1.0);

// Sectional complex coefficients τ_jk = a_jk − i b_jk/ω about G, base modes 0 sway, 1 heave,
// 2 roll (a_jk − i b_jk/ω = −ρ∫ψ_k n_j dl, hydro/section_solver.h). Roll about G: with z_G
// the height of G above the waterline, n₄^G = n₄^O + z_G n₂, so ψ₄^G = ψ₄^O + z_G ψ₂.
using Tau = Eigen::Matrix3cd;
Tau section_tau(const SectionCoefficients& c, double omega, double zg) {
  const double w = std::isfinite(omega) ? omega : 1.0;
  auto t = [&](double a, double b) { return cd(a, std::isfinite(omega) ? -b / w : 0.0); };
  const cd t22 = t(c.a22, c.b22), t33 = t(c.a33, c.b33), t44 = t(c.a44, c.b44),
           t24 = t(c.a24, c.b24);
  Tau m = Tau::Zero();
  m(0, 0) = t22;
  m(1, 1) = t33;
  m(0, 2) = m(2, 0) = t24 + zg * t22;
  m(2, 2) = t44 + 2.0 * zg * t24 + zg * zg * t22;
  return m;
}

// STF radiation with forward speed (derived in docs/physics.md, "Strip theory", from
// F_j = ρ∬ n_j (iω − U∂_x)φ dS, the speed-dependent body condition ∂φ/∂n = iω n_k + U m_k with
// m₅ = n₃, m₆ = −n₂, slender-body n₅ = −x n₃, n₆ = x n₂ and Stokes' theorem, which leaves end
// terms at the aft section x_A). With T_jk = A_jk − i B_jk/ω:
//   Ψ_k = c_k ψ_base(k): c = 1 (sway, heave, roll), c₅ = −x − iU/ω, c₆ = x + iU/ω;
//   j = 2, 3, 4: T_jk = ∫ c_k τ dx − (iU/ω) [c_k τ]_A
//   j = 5:       T_5k = −∫ x c_k τ dx + (iU/ω) (∫ c_k τ dx + x_A [c_k τ]_A)
//   j = 6:       T_6k =  ∫ x c_k τ dx − (iU/ω) (∫ c_k τ dx + x_A [c_k τ]_A)
// with τ = τ_{base(j), base(k)}; this reproduces STF's Table 1 (e.g. A₃₃ = ∫a₃₃ − U b₃₃^A/ω²,
// B₅₅ = ∫x²b₃₃ + U²/ω² ∫b₃₃ + U x_A² a₃₃^A + U²/ω² x_A b₃₃^A).
constexpr int kBase[6] = {-1, 0, 1, 2, 1, 0};  // mode → base sectional mode (surge: none)

Eigen::Matrix<cd, 6, 6> radiation_T(const std::vector<double>& x, const std::vector<double>& wt,
                                    const std::vector<Tau>& tau, double xa, const Tau* tau_a,
                                    double U, double omega) {
  const cd s = kI * U / omega;  // iU/ω
  auto ck = [&](int k, double xx) -> cd {
    if (k == 4) return -xx - s;
    if (k == 5) return xx + s;
    return 1.0;
  };
  Eigen::Matrix<cd, 6, 6> T = Eigen::Matrix<cd, 6, 6>::Zero();
  for (int j = 1; j < 6; ++j) {
    for (int k = 1; k < 6; ++k) {
      const int bj = kBase[j], bk = kBase[k];
      cd int_c = 0.0, int_xc = 0.0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        const cd v = ck(k, x[i]) * tau[i](bj, bk) * wt[i];
        int_c += v;
        int_xc += x[i] * v;
      }
      const cd end = tau_a ? ck(k, xa) * (*tau_a)(bj, bk) : cd(0.0);
      if (j <= 3) {
        T(j, k) = int_c - s * end;
      } else if (j == 4) {
        T(j, k) = -int_xc + s * (int_c + xa * end);
      } else {
        T(j, k) = int_xc - s * (int_c + xa * end);
      }
    }
  }
  return T;
}

// Cubic (Catmull–Rom) interpolation weights on a uniform grid.
struct Interp {
  int i0 = 0;
  std::array<double, 4> w{0, 0, 0, 0};
};
Interp interp_weights(const std::vector<double>& grid, double v) {
  Interp r;
  const int n = static_cast<int>(grid.size());
  if (n == 1) {
    r.w = {1, 0, 0, 0};
    return r;
  }
  const double h = (grid.back() - grid.front()) / (n - 1);
  double u = (v - grid.front()) / h;
  int i = std::clamp(static_cast<int>(std::floor(u)), 0, n - 2);
  double t = std::clamp(u - i, 0.0, 1.0);
  if (n < 4) {
    r.i0 = i;
    r.w = {1 - t, t, 0, 0};
    return r;
  }
  // points i−1, i, i+1, i+2 (clamped at the ends by shifting the stencil)
  int s0 = std::clamp(i - 1, 0, n - 4);
  t = u - (s0 + 1);
  r.i0 = s0;
  r.w = {0.5 * (-t * t * t + 2 * t * t - t), 0.5 * (3 * t * t * t - 5 * t * t + 2),
         0.5 * (-3 * t * t * t + 4 * t * t + t), 0.5 * (t * t * t - t * t)};
  return r;
}

}  // namespace

Database strip_theory(const buoyancy::Hull& hull, const StripTheoryOptions& o) {
  const std::string where = hull.source.empty() ? hull.name : hull.source;
  if (o.omegas_rad_s.empty()) throw Error(where + ": strip theory: no frequencies");
  for (std::size_t i = 0; i < o.omegas_rad_s.size(); ++i)
    if (!(o.omegas_rad_s[i] > 0.0) || (i && o.omegas_rad_s[i] <= o.omegas_rad_s[i - 1]))
      throw Error(where + ": strip theory: frequencies must be positive and ascending");
  auto ascending_positive = [](const std::vector<double>& v) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!(v[i] > 0.0) || (i && v[i] <= v[i - 1])) return false;
    return true;
  };
  if (!ascending_positive(o.wave_omegas_rad_s))
    throw Error(where + ": strip theory: wave frequencies must be positive and ascending");
  for (std::size_t i = 0; i < o.headings_rad.size(); ++i)
    if (!(o.headings_rad[i] >= 0.0 && o.headings_rad[i] < 2.0 * kPi) ||
        (i && o.headings_rad[i] <= o.headings_rad[i - 1]))
      throw Error(where + ": strip theory: headings must be ascending in [0, 2π)");
  if (o.panels < 4) throw Error(where + ": strip theory: panels: need at least 4");
  const double g = o.gravity_m_s2, rho = hull.water_density_kg_m3;
  const HullStations hs = cut_stations(hull, o.stations, o.panels, g);
  const double L = hs.waterline_length_m, zg = hs.z_g_m;
  const std::size_t ns = hs.x_m.size();
  const bool has_transom = hs.transom_area_m2 > 0.0;

  Database db;
  db.method = Method::kStripTheory;
  db.density_kg_m3 = rho;
  db.gravity_m_s2 = g;
  db.omegas_rad_s = o.omegas_rad_s;
  db.excitation_omegas_rad_s = o.wave_omegas_rad_s.empty() ? o.omegas_rad_s : o.wave_omegas_rad_s;
  db.headings_rad = o.headings_rad.empty() ? std::vector<double>{kPi} : o.headings_rad;
  std::vector<double> speeds = o.speeds_m_s;
  if (speeds.empty())
    for (double fn : o.froude_numbers) speeds.push_back(fn * std::sqrt(g * L));
  std::sort(speeds.begin(), speeds.end());
  {
    std::ostringstream s;
    s << "strip theory (STF 1970; " << o.stations << " stations, " << o.panels
      << " panels per half section, " << speeds.size() << " speeds, " << db.headings_rad.size()
      << " headings)";
    db.label = s.str();
    db.source = where;
  }
  db.has_hydrostatic_stiffness = true;
  db.hydrostatic_stiffness = hs.hydrostatics.stiffness;

  // --- radiation: sectional coefficients at every ω_e of the axis, and at ω = ∞ ------------
  auto solve_all = [&](double w) {
    std::vector<Tau> t(ns, Tau::Zero());
    for (std::size_t i = 0; i < ns; ++i)
      if (hs.sections[i].nodes.size() >= 2)
        t[i] = section_tau(section_coefficients(hs.sections[i], w, rho, g), w, zg);
    Tau ta = Tau::Zero();
    if (has_transom) ta = section_tau(section_coefficients(hs.transom, w, rho, g), w, zg);
    return std::make_pair(t, ta);
  };
  const auto inf = solve_all(INFINITY);
  std::vector<std::pair<std::vector<Tau>, Tau>> rad;
  for (double w : db.omegas_rad_s) rad.push_back(solve_all(w));

  const RollDampingInput rdi = roll_damping_input(hull, hs);
  for (double U : speeds) {
    SpeedData sd;
    sd.speed_m_s = U;
    for (std::size_t f = 0; f < db.omegas_rad_s.size(); ++f) {
      const double w = db.omegas_rad_s[f];
      const auto T = radiation_T(hs.x_m, hs.weight_m, rad[f].first, hs.x_aft_m,
                                 has_transom ? &rad[f].second : nullptr, U, w);
      sd.added_mass.push_back(T.real());
      sd.damping.push_back(-w * T.imag());
      Matrix6d bv = Matrix6d::Zero();
      if (o.viscous_roll_damping)
        bv(3, 3) = ikeda_roll_damping(rdi, w, U, o.roll_amplitude_rad).total();
      sd.viscous_damping.push_back(bv);
    }
    // A(∞), B(∞): T is a polynomial in 1/ω; at ω = 10⁶ the U/ω, U²/ω² parts of A vanish and
    // −ω Im T leaves the U-proportional damping of the end and coupling terms.
    const double wbig = 1e6;
    const auto Ti = radiation_T(hs.x_m, hs.weight_m, inf.first, hs.x_aft_m,
                                has_transom ? &inf.second : nullptr, U, wbig);
    sd.added_mass_inf = Ti.real();
    sd.damping_inf = -wbig * Ti.imag();
    db.speeds.push_back(sd);
  }

  // --- excitation -------------------------------------------------------------------------
  // Froude–Krylov over the wetted mesh (exact linear FK of the 3D hull):
  //   F_FK,j = −ρ g ∬_{S_w} e^{kz} e^{−ik(x cos β + y sin β)} n_j dS,  n out of the hull,
  // (x, y from G, z from the waterline; n₄₋₆ = (r − r_G) × n), per unit wave amplitude with the
  // phase relative to the wave at G. Each wetted piece by the 3-point edge-midpoint rule.
  struct WetPiece {
    Vector3d c[3];  // quadrature points
    Vector3d n_area;
  };
  std::vector<WetPiece> wet;
  for (const auto& t : hs.mesh.triangles) {
    const Vector3d v[3] = {hs.mesh.vertices[t[0]], hs.mesh.vertices[t[1]], hs.mesh.vertices[t[2]]};
    std::array<buoyancy::ClipTriangle, 2> pieces;
    const int np = buoyancy::clip_triangle({-v[0].z(), -v[1].z(), -v[2].z()}, pieces);
    for (int p = 0; p < np; ++p) {
      Vector3d q[3];
      for (int k = 0; k < 3; ++k) {
        const auto& w = pieces[p][k].w;
        q[k] = w[0] * v[0] + w[1] * v[1] + w[2] * v[2];
      }
      WetPiece wp;
      wp.n_area = 0.5 * (q[1] - q[0]).cross(q[2] - q[0]);
      for (int k = 0; k < 3; ++k) wp.c[k] = 0.5 * (q[k] + q[(k + 1) % 3]);
      wet.push_back(wp);
    }
  }
  const Vector3d r_g(0.0, 0.0, zg);
  const std::size_t nh = db.headings_rad.size(), nw = db.excitation_omegas_rad_s.size();
  std::vector<std::vector<Vector6c>> fk(nh, std::vector<Vector6c>(nw, Vector6c::Zero()));
  for (std::size_t h = 0; h < nh; ++h) {
    const double cb = std::cos(db.headings_rad[h]), sb = std::sin(db.headings_rad[h]);
    for (std::size_t f = 0; f < nw; ++f) {
      const double w = db.excitation_omegas_rad_s[f], k = w * w / g;
      Vector6c F = Vector6c::Zero();
      for (const auto& p : wet) {
        for (int q = 0; q < 3; ++q) {
          const Vector3d& x = p.c[q];
          const cd e = std::exp(cd(k * x.z(), -k * (x.x() * cb + x.y() * sb))) / 3.0;
          const Vector3d m = (x - r_g).cross(p.n_area);
          for (int j = 0; j < 3; ++j) F(j) += e * p.n_area(j);
          for (int j = 0; j < 3; ++j) F(3 + j) += e * m(j);
        }
      }
      fk[h][f] = -rho * g * F;
    }
  }

  // Diffraction (STF, Haskind form with the 2D radiation potentials at ω_e):
  //   f_j^D(x) = ρ ω ω_e e^{−ikx cos β} ∫_C ψ_j e^{kz} e^{−iky sin β} (n_z − i n_y sin β) dl,
  //   j = 2, 3, 4 (per unit wave amplitude); F_j^D = ∫ f_j^D dx + (U/(iω_e)) f_j^D(x_A),
  //   F_5^D = −∫ (x + U/(iω_e)) f_3^D dx − (U/(iω_e)) x_A f_3^D(x_A),
  //   F_6^D =  ∫ (x + U/(iω_e)) f_2^D dx + (U/(iω_e)) x_A f_2^D(x_A).
  // ω_e < 0 (following seas faster than the waves): ψ(ω_e) = conj ψ(|ω_e|).
  const double wmin = o.min_encounter_fraction * std::sqrt(g / L);
  std::vector<double> need;
  for (double U : speeds)
    for (double b : db.headings_rad)
      for (double w : db.excitation_omegas_rad_s)
        need.push_back(std::max(wmin, std::abs(w - w * w / g * U * std::cos(b))));
  std::vector<double> grid;
  if (o.excitation_grid <= 0) {
    grid = need;
    std::sort(grid.begin(), grid.end());
    grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  } else {
    // uniform in ln ω_e (the potentials vary on a scale proportional to ω_e)
    const double lo = std::log(*std::min_element(need.begin(), need.end()));
    const double hi = std::log(*std::max_element(need.begin(), need.end()));
    const int n = hi > lo ? o.excitation_grid : 1;
    for (int i = 0; i < n; ++i) grid.push_back(n == 1 ? lo : lo + (hi - lo) * i / (n - 1));
  }
  const bool log_grid = o.excitation_grid > 0;
  std::vector<double> grid_w = grid;
  if (log_grid)
    for (double& v : grid_w) v = std::exp(v);
  // ψ about G at each station (and the transom) on the grid: [grid][station] (3 × panels)
  const std::size_t nst = ns + (has_transom ? 1 : 0);
  std::vector<std::vector<Eigen::MatrixXcd>> psi(grid.size(), std::vector<Eigen::MatrixXcd>(nst));
  std::vector<const Section*> secs;
  for (const auto& s : hs.sections) secs.push_back(&s);
  if (has_transom) secs.push_back(&hs.transom);
  std::vector<std::vector<Vector2d>> mids(nst), nrms(nst);
  std::vector<std::vector<double>> lens(nst);
  for (std::size_t gi = 0; gi < grid.size(); ++gi) {
    for (std::size_t i = 0; i < nst; ++i) {
      if (secs[i]->nodes.size() < 2) continue;
      const SectionCoefficients c = section_coefficients(*secs[i], grid_w[gi], rho, g);
      Eigen::MatrixXcd m(3, c.psi2.size());
      m.row(0) = c.psi2.transpose();
      m.row(1) = c.psi3.transpose();
      m.row(2) = (c.psi4 + zg * c.psi2).transpose();
      psi[gi][i] = m;
      if (gi == 0) {
        SectionSolver geom(*secs[i], INFINITY, 0);
        mids[i] = geom.midpoints();
        nrms[i] = geom.normals();
        lens[i] = geom.lengths();
      }
    }
  }
  for (double U : speeds) {
    SpeedData& sd = *std::find_if(db.speeds.begin(), db.speeds.end(),
                                  [&](const SpeedData& s) { return s.speed_m_s == U; });
    sd.froude_krylov = fk;
    sd.scattered.assign(nh, std::vector<Vector6c>(nw, Vector6c::Zero()));
    for (std::size_t h = 0; h < nh; ++h) {
      const double cb = std::cos(db.headings_rad[h]), sb = std::sin(db.headings_rad[h]);
      for (std::size_t f = 0; f < nw; ++f) {
        const double w = db.excitation_omegas_rad_s[f], k = w * w / g;
        double we = w - k * U * cb;
        const double sgn = we < 0.0 ? -1.0 : 1.0;
        const double wa = std::max(wmin, std::abs(we));
        we = sgn * wa;
        Interp ip;
        if (log_grid) {
          ip = interp_weights(grid, std::log(wa));
        } else {  // exact solves: the grid holds this |ω_e|
          ip.i0 = static_cast<int>(std::lower_bound(grid.begin(), grid.end(), wa) - grid.begin());
          ip.w = {1.0, 0.0, 0.0, 0.0};
        }
        // sectional f_j^D for j = sway, heave, roll (about G)
        auto fD = [&](std::size_t i, double x) {
          Eigen::Vector3cd out = Eigen::Vector3cd::Zero();
          if (secs[i]->nodes.size() < 2) return out;
          const int np = static_cast<int>(mids[i].size());
          Eigen::MatrixXcd ps = Eigen::MatrixXcd::Zero(3, np);
          for (int q = 0; q < 4; ++q)
            if (ip.w[q] != 0.0) ps += ip.w[q] * psi[ip.i0 + q][i];
          if (sgn < 0.0) ps = ps.conjugate();
          // both halves: starboard point (−y, z), normal (−n_y, n_z); ψ₂, ψ₄ odd, ψ₃ even
          for (int p = 0; p < np; ++p) {
            const Vector2d& m = mids[i][p];
            const Vector2d& n = nrms[i][p];
            for (int side = 0; side < 2; ++side) {
              const double y = side ? -m.x() : m.x(), ny = side ? -n.x() : n.x();
              const cd kern =
                  std::exp(cd(k * m.y(), -k * y * sb)) * cd(n.y(), -ny * sb) * lens[i][p];
              const double odd = side ? -1.0 : 1.0;
              out(0) += odd * ps(0, p) * kern;
              out(1) += ps(1, p) * kern;
              out(2) += odd * ps(2, p) * kern;
            }
          }
          return Eigen::Vector3cd(rho * w * we * std::exp(cd(0.0, -k * x * cb)) * out);
        };
        const cd s = U / (kI * we);  // U/(iω_e)
        Eigen::Vector3cd I0 = Eigen::Vector3cd::Zero(), I1 = Eigen::Vector3cd::Zero();
        for (std::size_t i = 0; i < ns; ++i) {
          const Eigen::Vector3cd fd = fD(i, hs.x_m[i]) * hs.weight_m[i];
          I0 += fd;
          I1 += hs.x_m[i] * fd;
        }
        Eigen::Vector3cd fa = Eigen::Vector3cd::Zero();
        const double xa = hs.x_aft_m;
        if (has_transom) fa = fD(ns, xa);
        Vector6c F = Vector6c::Zero();
        F(1) = I0(0) + s * fa(0);
        F(2) = I0(1) + s * fa(1);
        F(3) = I0(2) + s * fa(2);
        F(4) = -(I1(1) + s * I0(1)) - s * xa * fa(1);
        F(5) = (I1(0) + s * I0(0)) + s * xa * fa(0);
        sd.scattered[h][f] = F;
      }
    }
  }
  return db;
}

std::vector<std::string> strip_theory_validity(const buoyancy::Hull& hull,
                                               const StripTheoryOptions& o) {
  std::vector<std::string> out;
  const Eigen::Vector3d e = hull.extent_m();
  char b[320];
  if (e.y() > 0 && e.x() / e.y() < kStripMinLengthBeam) {
    std::snprintf(b, sizeof b,
                  "%s: strip theory outside its validity: L/B = %.3g (%.4g m / %.4g m) where it "
                  "assumes a slender hull (L/B >= %.3g): the database is a rough estimate",
                  hull.source.c_str(), e.x() / e.y(), e.x(), e.y(), kStripMinLengthBeam);
    out.push_back(b);
  }
  double u_max = 0.0;
  for (double u : o.speeds_m_s) u_max = std::max(u_max, u);
  for (double fn : o.froude_numbers)
    u_max = std::max(u_max, fn * std::sqrt(o.gravity_m_s2 * e.x()));
  const double fn_max = e.x() > 0 ? u_max / std::sqrt(o.gravity_m_s2 * e.x()) : 0.0;
  if (fn_max > kStripMaxFroude) {
    std::snprintf(b, sizeof b,
                  "%s: strip theory outside its validity: Fn up to %.3g where it assumes a "
                  "moderate speed (Fn <= %.2g): the fastest speeds' data are rough estimates",
                  hull.source.c_str(), fn_max, kStripMaxFroude);
    out.push_back(b);
  }
  return out;
}

}  // namespace seaway::hydro
