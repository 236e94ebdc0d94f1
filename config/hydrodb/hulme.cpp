#include "config/hydrodb/hulme.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "ocean/constants.h"

namespace seaway::config {

namespace {

// monotone piecewise-cubic Hermite interpolation (Fritsch & Carlson 1980)
double pchip(const std::vector<double>& x, const std::vector<double>& y, double t) {
  const std::size_t n = x.size();
  if (t <= x.front()) return y.front();
  if (t >= x.back()) return y.back();
  std::size_t i = std::upper_bound(x.begin(), x.end(), t) - x.begin() - 1;
  auto slope = [&](std::size_t k) { return (y[k + 1] - y[k]) / (x[k + 1] - x[k]); };
  auto deriv = [&](std::size_t k) {
    if (k == 0) return slope(0);
    if (k == n - 1) return slope(n - 2);
    const double d0 = slope(k - 1), d1 = slope(k);
    if (d0 * d1 <= 0) return 0.0;
    const double h0 = x[k] - x[k - 1], h1 = x[k + 1] - x[k];
    const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
    return (w1 + w2) / (w1 / d0 + w2 / d1);
  };
  const double h = x[i + 1] - x[i], s = (t - x[i]) / h;
  const double m0 = deriv(i) * h, m1 = deriv(i + 1) * h;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y[i] + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * y[i + 1] +
         (s3 - s2) * m1;
}

// Gauss–Legendre on [0, π/2] of f (64 points by composite 8×8)
template <class F>
double integrate_theta(F f) {
  static const double xg[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                               -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                               0.7966664774136267,  0.9602898564975363};
  static const double wg[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                               0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                               0.2223810344533745, 0.1012285362903763};
  const int panels = 16;
  const double L = M_PI / 2 / panels;
  double s = 0;
  for (int p = 0; p < panels; ++p) {
    const double a = p * L;
    for (int q = 0; q < 8; ++q) s += wg[q] * f(a + 0.5 * L * (xg[q] + 1)) * 0.5 * L;
  }
  return s;
}

}  // namespace

std::vector<HulmeRow> read_hulme_table(const std::filesystem::path& csv) {
  const std::string text = read_file(csv);
  std::istringstream is(text);
  std::vector<HulmeRow> rows;
  std::string line;
  int ln = 0;
  bool header = false;
  while (std::getline(is, line)) {
    ++ln;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) f.push_back(c);
    const std::string where = csv.string() + ": line " + std::to_string(ln);
    if (f.size() < 2) throw Error(where + ": expected ka, A_nd, B_nd");
    auto num = [&](std::size_t i, const char* name) {
      if (i >= f.size() || f[i].empty()) return std::nan("");
      if (f[i] == "inf") return std::numeric_limits<double>::infinity();
      char* e = nullptr;
      const double v = std::strtod(f[i].c_str(), &e);
      if (e == f[i].c_str()) throw Error(where + ": " + name + ": not a number '" + f[i] + "'");
      return v;
    };
    rows.push_back({num(0, "ka"), num(1, "A_nd"), num(2, "B_nd")});
  }
  if (rows.size() < 4) throw Error(csv.string() + ": too few rows");
  return rows;
}

Vector6c hemisphere_froude_krylov(double a, double k, double beta, double rho, double g) {
  // points a(sinθ cosφ, sinθ sinφ, −cosθ), outward normal the same direction, dS = a² sinθ;
  // F = −∫ p n dS, ∫e^{−ix cos(φ−β)} dφ = 2π J₀(x), ∫e^{−ix cos(φ−β)} cos φ dφ = −2πi J₁(x) cos β
  const double ka = k * a;
  const double i3 = integrate_theta([&](double th) {
    return std::exp(-ka * std::cos(th)) * std::cyl_bessel_j(0.0, ka * std::sin(th)) * std::cos(th) *
           std::sin(th);
  });
  const double i1 = integrate_theta([&](double th) {
    const double s = std::sin(th);
    return std::exp(-ka * std::cos(th)) * std::cyl_bessel_j(1.0, ka * s) * s * s;
  });
  Vector6c f = Vector6c::Zero();
  const double c = 2 * M_PI * rho * g * a * a;
  f[0] = std::complex<double>(0, c * i1 * std::cos(beta));
  f[1] = std::complex<double>(0, c * i1 * std::sin(beta));
  f[2] = c * i3;
  return f;
}

hydro::Database hulme_hemisphere(const std::filesystem::path& heave_csv,
                                 const std::filesystem::path& surge_csv, const HulmeOptions& o) {
  const auto heave = read_hulme_table(heave_csv);
  const auto surge = read_hulme_table(surge_csv);
  auto split = [](const std::vector<HulmeRow>& t, std::vector<double>& x, std::vector<double>& ya,
                  std::vector<double>& yb, double& a_inf, double& a0) {
    for (const auto& r : t) {
      if (std::isinf(r.ka)) {
        a_inf = r.a_nd;
        continue;
      }
      if (r.ka == 0) a0 = r.a_nd;
      x.push_back(r.ka);
      ya.push_back(r.a_nd);
      yb.push_back(std::isnan(r.b_nd) ? 0.0 : r.b_nd);  // B(0) = 0 (blank in the table)
    }
  };
  std::vector<double> hx, ha, hb, sx, sa, sb;
  double h_inf = 0, h0 = 0, s_inf = 0, s0 = 0;
  split(heave, hx, ha, hb, h_inf, h0);
  split(surge, sx, sa, sb, s_inf, s0);
  const double a = o.radius_m, rho = o.density_kg_m3, g = o.gravity_m_s2;
  const double m0 = rho * 2.0 / 3.0 * M_PI * a * a * a;
  hydro::Database db;
  db.method = hydro::Method::kAnalytic;
  db.label = "Hulme (1982) hemisphere, R = " + std::to_string(a).substr(0, 4) + " m";
  db.source = heave_csv.filename().string() + ", " + surge_csv.filename().string();
  db.density_kg_m3 = rho;
  db.gravity_m_s2 = g;
  const double w0 = std::sqrt(o.ka_min * g / a), w1 = std::sqrt(o.ka_max * g / a);
  hydro::SpeedData sd;
  for (int k = 0; k < o.frequencies; ++k) {
    const double w = w0 + (w1 - w0) * k / (o.frequencies - 1);
    const double ka = w * w * a / g;
    db.omegas_rad_s.push_back(w);
    Matrix6d A = Matrix6d::Zero(), B = Matrix6d::Zero();
    A(0, 0) = A(1, 1) = m0 * pchip(sx, sa, ka);
    B(0, 0) = B(1, 1) = m0 * w * pchip(sx, sb, ka);
    A(2, 2) = m0 * pchip(hx, ha, ka);
    B(2, 2) = m0 * w * pchip(hx, hb, ka);
    sd.added_mass.push_back(A);
    sd.damping.push_back(B);
  }
  sd.added_mass_inf(0, 0) = sd.added_mass_inf(1, 1) = m0 * s_inf;
  sd.added_mass_inf(2, 2) = m0 * h_inf;
  sd.has_added_mass_zero = true;
  sd.added_mass_zero(0, 0) = sd.added_mass_zero(1, 1) = m0 * s0;
  sd.added_mass_zero(2, 2) = m0 * h0;
  db.excitation_omegas_rad_s = db.omegas_rad_s;
  for (double d : o.headings_deg) db.headings_rad.push_back(ocean::deg_to_rad(d));
  const double C33 = rho * g * M_PI * a * a;
  sd.froude_krylov.assign(db.headings_rad.size(), {});
  sd.scattered.assign(db.headings_rad.size(), {});
  for (std::size_t h = 0; h < db.headings_rad.size(); ++h) {
    const double beta = db.headings_rad[h];
    for (std::size_t k = 0; k < db.omegas_rad_s.size(); ++k) {
      const double w = db.omegas_rad_s[k], kk = w * w / g;
      const Matrix6d& A = sd.added_mass[k];
      const Matrix6d& B = sd.damping[k];
      Vector6c X = Vector6c::Zero();
      // Haskind magnitudes, long-wave phases (see the header)
      const double x3 = std::sqrt(2 * rho * g * g * g * B(2, 2) / (w * w * w));
      const std::complex<double> p3(C33 - w * w * A(2, 2), w * B(2, 2));
      X[2] = x3 * p3 / std::abs(p3);
      const double x1 = std::sqrt(4 * rho * g * g * g * B(0, 0) / (w * w * w));
      const std::complex<double> p1(B(0, 0), w * (m0 + A(0, 0)));
      const std::complex<double> u1 = p1 / std::abs(p1);
      X[0] = x1 * u1 * std::cos(beta);
      X[1] = x1 * u1 * std::sin(beta);
      for (int i = 0; i < 6; ++i)
        if (std::abs(X[i]) < 1e-12 * x3) X[i] = 0;
      const Vector6c fk = hemisphere_froude_krylov(a, kk, beta, rho, g);
      sd.froude_krylov[h].push_back(fk);
      sd.scattered[h].push_back(X - fk);
    }
  }
  db.speeds.push_back(sd);
  db.has_hydrostatic_stiffness = true;
  db.hydrostatic_stiffness(2, 2) = C33;
  hydro::validate(db, "hulme_hemisphere");
  return db;
}

}  // namespace seaway::config
