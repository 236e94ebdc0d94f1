#include "hydro/database.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/text.h"
#include "ocean/dispersion.h"

namespace seaway::hydro {

namespace {

constexpr double kTwoPi = 6.283185307179586;

void check_axis(const std::vector<double>& a, const std::string& where, const char* field,
                bool positive, bool allow_empty) {
  if (a.empty()) {
    if (allow_empty) return;
    throw Error(where + ": " + field + ": empty");
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i]))
      throw Error(where + ": " + field + "[" + std::to_string(i) + "]: not finite");
    if (positive && !(a[i] > 0.0))
      throw Error(where + ": " + field + "[" + std::to_string(i) + "]: must be > 0, got " +
                  num(a[i]));
    if (i > 0 && !(a[i] > a[i - 1]))
      throw Error(where + ": " + field + "[" + std::to_string(i) + "]: not ascending (" +
                  num(a[i - 1]) + " then " + num(a[i]) + ")");
  }
}

template <class M>
void check_finite(const M& m, const std::string& where, const std::string& field) {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      const auto v = m(r, c);
      if (!std::isfinite(std::abs(v)))
        throw Error(where + ": " + field + "(" + std::to_string(r + 1) + "," +
                    std::to_string(c + 1) + "): not finite");
    }
}

template <class V>
void check_exc(const std::vector<std::vector<V>>& x, const Database& db, const std::string& where,
               const std::string& field) {
  if (x.empty()) return;
  if (x.size() != db.headings_rad.size())
    throw Error(where + ": " + field + ": " + std::to_string(x.size()) + " headings, expected " +
                std::to_string(db.headings_rad.size()));
  for (std::size_t h = 0; h < x.size(); ++h) {
    if (x[h].size() != db.excitation_omegas_rad_s.size())
      throw Error(where + ": " + field + "[" + std::to_string(h) +
                  "]: " + std::to_string(x[h].size()) + " frequencies, expected " +
                  std::to_string(db.excitation_omegas_rad_s.size()));
    for (std::size_t k = 0; k < x[h].size(); ++k)
      check_finite(x[h][k], where,
                   field + "[" + std::to_string(h) + "][" + std::to_string(k) + "]");
  }
}

// ω outside [lo, hi]: error unless the tail is allowed
void range_check(const std::vector<double>& axis, double w, const InterpolationOptions& o,
                 const char* what) {
  if (o.frequency_tail) return;
  const double lo = axis.front(), hi = axis.back();
  const double tol = 1e-9 * hi;
  if (w < lo - tol || w > hi + tol)
    throw Error(std::string(what) + ": frequency " + num(w) +
                " rad/s is outside the data's range " + num(lo) + " to " + num(hi) +
                " rad/s (no extrapolation; ask for the tail)");
}

// speed bracket
Bracket speed_bracket(const Database& db, double U, const InterpolationOptions& o) {
  std::vector<double> us;
  us.reserve(db.speeds.size());
  for (const auto& s : db.speeds) us.push_back(s.speed_m_s);
  const double tol = 1e-9 * (1.0 + std::abs(us.back()));
  if (!o.hold_speed && (U < us.front() - tol || U > us.back() + tol))
    throw Error("hydrodynamic database (" + db.label + "): speed " + num(U) +
                " m/s is outside the data's speeds " + num(us.front()) + " to " + num(us.back()) +
                " m/s");
  return bracket(us, U);
}

// tail exponent n of B − B∞ ∝ ω⁻ⁿ from the last two points
double tail_exponent(double w1, double b1, double w2, double b2) {
  if (b1 == 0.0 || b2 == 0.0 || (b1 > 0) != (b2 > 0) || w2 <= w1) return 3.0;
  const double n = -std::log(b2 / b1) / std::log(w2 / w1);
  if (!std::isfinite(n)) return 3.0;
  return std::clamp(n, 1.0, 8.0);
}

Radiation radiation_one_speed(const Database& db, const SpeedData& s, double w) {
  const auto& om = db.omegas_rad_s;
  const std::size_t n = om.size();
  Radiation r;
  const bool visc = !s.viscous_damping.empty();
  if (w >= om.front() && w <= om.back()) {
    const Bracket b = bracket(om, w);
    const std::size_t j = std::min(b.i + 1, n - 1);
    r.added_mass = (1 - b.w) * s.added_mass[b.i] + b.w * s.added_mass[j];
    r.damping = (1 - b.w) * s.damping[b.i] + b.w * s.damping[j];
    if (visc) r.viscous_damping = (1 - b.w) * s.viscous_damping[b.i] + b.w * s.viscous_damping[j];
    return r;
  }
  if (w > om.back()) {
    // high-frequency tail: A − A∞ ∝ ω⁻² (Kramers–Kronig with B decaying faster than ω⁻¹),
    // B − B∞ ∝ ω⁻ⁿ (e.g. Perez & Fossen 2008 use n = 3–4 for the tail); docs/physics.md
    const double wl = om.back();
    const double q = wl / w;
    r.added_mass = s.added_mass_inf + (s.added_mass[n - 1] - s.added_mass_inf) * q * q;
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 6; ++c) {
        const double b2 = s.damping[n - 1](a, c) - s.damping_inf(a, c);
        const double b1 = n > 1 ? s.damping[n - 2](a, c) - s.damping_inf(a, c) : 0.0;
        const double e = n > 1 ? tail_exponent(om[n - 2], b1, wl, b2) : 3.0;
        r.damping(a, c) = s.damping_inf(a, c) + b2 * std::pow(q, e);
      }
    if (visc) r.viscous_damping = s.viscous_damping[n - 1];
    return r;
  }
  // low-frequency tail: A held (or interpolated to A(0)), B − B∞ linear to 0 at ω = 0
  const double w0 = om.front();
  const double f = std::max(w, 0.0) / w0;
  r.added_mass =
      s.has_added_mass_zero ? (1 - f) * s.added_mass_zero + f * s.added_mass[0] : s.added_mass[0];
  // (entries of A(0) that do not exist, finite depth: A held)
  for (const auto& p : s.added_mass_zero_undefined)
    r.added_mass(p[0], p[1]) = s.added_mass[0](p[0], p[1]);
  for (int a = 0; a < 6; ++a)
    for (int c = 0; c < 6; ++c) {
      // B − B∞ ∝ ω^p below the data, p from the first two samples (clamped to [1, 6])
      const double b0 = s.damping[0](a, c) - s.damping_inf(a, c);
      double p = 1.0;
      if (n > 1) {
        const double b1 = s.damping[1](a, c) - s.damping_inf(a, c);
        if (b0 != 0 && b1 != 0 && (b0 > 0) == (b1 > 0)) {
          const double e = std::log(b1 / b0) / std::log(om[1] / om[0]);
          if (std::isfinite(e)) p = std::clamp(e, 1.0, 6.0);
        }
      }
      r.damping(a, c) = s.damping_inf(a, c) + b0 * std::pow(f, p);
    }
  if (visc) r.viscous_damping = s.viscous_damping[0];
  return r;
}

Vector6c exc_one(const Database& db, const std::vector<std::vector<Vector6c>>& x, std::size_t h,
                 double w) {
  const auto& om = db.excitation_omegas_rad_s;
  const std::size_t n = om.size();
  if (w <= om.front()) return x[h][0];
  if (w >= om.back()) {
    const double q = om.back() / w;
    return x[h][n - 1] * (q * q);
  }
  const Bracket b = bracket(om, w);
  return (1 - b.w) * x[h][b.i] + b.w * x[h][std::min(b.i + 1, n - 1)];
}

const std::vector<std::vector<Vector6c>>& table(const SpeedData& s, Excitation p) {
  return p == Excitation::kFroudeKrylov ? s.froude_krylov : s.scattered;
}

Vector6c exc_speed(const Database& db, const SpeedData& s, Excitation part, double w, double beta) {
  if (part == Excitation::kTotal)
    return exc_speed(db, s, Excitation::kFroudeKrylov, w, beta) +
           exc_speed(db, s, Excitation::kScattered, w, beta);
  const auto& x = table(s, part);
  if (x.empty())
    throw Error("hydrodynamic database (" + db.label + "): no " +
                (part == Excitation::kFroudeKrylov ? "Froude-Krylov" : "scattered") +
                " excitation");
  const auto& hs = db.headings_rad;
  double b = std::fmod(beta, kTwoPi);
  if (b < 0) b += kTwoPi;
  // port–starboard symmetric data (headings within [0, π]): X(2π − β) = S X(β)
  bool mirror = false;
  if (hs.size() > 1 && hs.back() <= M_PI + 1e-9 && b > M_PI + 1e-9) {
    b = kTwoPi - b;
    mirror = true;
  }
  Vector6c v;
  if (hs.size() == 1) {
    if (std::abs(std::remainder(b - hs[0], kTwoPi)) > 1e-6)
      throw Error("hydrodynamic database (" + db.label + "): heading " + num(beta) +
                  " rad not in the data (one heading, " + num(hs[0]) + " rad)");
    v = exc_one(db, x, 0, w);
  } else {
    // periodic linear interpolation (the interval from the last heading to the first + 2π
    // closes the circle when the headings do not span a symmetric half)
    std::size_t i0, i1;
    double t;
    if (b >= hs.front() && b <= hs.back()) {
      const Bracket br = bracket(hs, b);
      i0 = br.i;
      i1 = std::min(br.i + 1, hs.size() - 1);
      t = br.w;
    } else if (hs.back() <= M_PI + 1e-9) {
      // symmetric half, β outside [β_first, β_last]: clamp to the nearest end
      i0 = i1 = (b < hs.front()) ? 0 : hs.size() - 1;
      const double gap = b < hs.front() ? hs.front() - b : b - hs.back();
      if (gap > 1e-6)
        throw Error("hydrodynamic database (" + db.label + "): heading " + num(beta) +
                    " rad outside the data's headings");
      t = 0;
    } else {
      i0 = hs.size() - 1;
      i1 = 0;
      const double span = hs.front() + kTwoPi - hs.back();
      const double d = b >= hs.back() ? b - hs.back() : b + kTwoPi - hs.back();
      t = d / span;
    }
    v = (1 - t) * exc_one(db, x, i0, w) + t * exc_one(db, x, i1, w);
  }
  if (mirror) {
    v[1] = -v[1];
    v[3] = -v[3];
    v[5] = -v[5];
  }
  return v;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& d) {
  Eigen::Matrix3d s;
  s << 0, -d.z(), d.y(), d.z(), 0, -d.x(), -d.y(), d.x(), 0;
  return s;
}

}  // namespace

Bracket bracket(const std::vector<double>& a, double x) {
  Bracket b;
  if (a.size() < 2) return b;
  if (x <= a.front()) return b;
  if (x >= a.back()) {
    b.i = a.size() - 2;
    b.w = 1.0;
    return b;
  }
  const auto it = std::upper_bound(a.begin(), a.end(), x);
  b.i = static_cast<std::size_t>(it - a.begin()) - 1;
  b.w = (x - a[b.i]) / (a[b.i + 1] - a[b.i]);
  return b;
}

void validate(const Database& db, const std::string& where) {
  if (!(db.density_kg_m3 > 0) || !std::isfinite(db.density_kg_m3))
    throw Error(where + ": density: must be positive and finite");
  if (!(db.gravity_m_s2 > 0) || !std::isfinite(db.gravity_m_s2))
    throw Error(where + ": gravity: must be positive and finite");
  if (!(db.depth_m > 0)) throw Error(where + ": depth: must be positive (inf = deep)");
  check_axis(db.omegas_rad_s, where, "frequencies", true, false);
  check_axis(db.headings_rad, where, "headings", false, true);
  for (std::size_t i = 0; i < db.headings_rad.size(); ++i)
    if (db.headings_rad[i] < 0 || db.headings_rad[i] >= kTwoPi)
      throw Error(where + ": headings[" + std::to_string(i) + "]: must lie in [0, 2 pi), got " +
                  num(db.headings_rad[i]));
  if (db.speeds.empty()) throw Error(where + ": speeds: empty");
  bool any_exc = false;
  for (std::size_t s = 0; s < db.speeds.size(); ++s) {
    const SpeedData& d = db.speeds[s];
    const std::string w = where + ": speed " + num(d.speed_m_s) + " m/s";
    if (!std::isfinite(d.speed_m_s)) throw Error(where + ": speeds: not finite");
    if (s > 0 && !(d.speed_m_s > db.speeds[s - 1].speed_m_s))
      throw Error(where + ": speeds: not ascending");
    const std::size_t n = db.omegas_rad_s.size();
    if (d.added_mass.size() != n || d.damping.size() != n)
      throw Error(w + ": added_mass/damping: " + std::to_string(d.added_mass.size()) + "/" +
                  std::to_string(d.damping.size()) + " matrices for " + std::to_string(n) +
                  " frequencies");
    if (!d.viscous_damping.empty() && d.viscous_damping.size() != n)
      throw Error(w + ": viscous_damping: wrong number of matrices");
    for (std::size_t k = 0; k < n; ++k) {
      check_finite(d.added_mass[k], w, "added_mass[" + std::to_string(k) + "]");
      check_finite(d.damping[k], w, "damping[" + std::to_string(k) + "]");
      if (!d.viscous_damping.empty())
        check_finite(d.viscous_damping[k], w, "viscous_damping[" + std::to_string(k) + "]");
    }
    check_finite(d.added_mass_inf, w, "added_mass_inf");
    check_finite(d.damping_inf, w, "damping_inf");
    if (d.has_added_mass_zero) check_finite(d.added_mass_zero, w, "added_mass_zero");
    if (!d.froude_krylov.empty() || !d.scattered.empty()) any_exc = true;
    if (!d.drift_far_field.empty() || !d.drift_near_field.empty() ||
        !d.drift_far_field_fixed.empty() || !d.drift_near_field_fixed.empty())
      any_exc = true;
  }
  if (any_exc) {
    check_axis(db.excitation_omegas_rad_s, where, "excitation frequencies", true, false);
    if (db.headings_rad.empty()) throw Error(where + ": headings: empty but excitation given");
    for (const SpeedData& d : db.speeds) {
      const std::string w = where + ": speed " + num(d.speed_m_s) + " m/s";
      check_exc(d.froude_krylov, db, w, "froude_krylov");
      check_exc(d.scattered, db, w, "scattered");
      check_exc(d.drift_far_field, db, w, "drift_far_field");
      check_exc(d.drift_near_field, db, w, "drift_near_field");
      check_exc(d.drift_far_field_fixed, db, w, "drift_far_field_fixed");
      check_exc(d.drift_near_field_fixed, db, w, "drift_near_field_fixed");
    }
  }
  if (db.has_hydrostatic_stiffness) check_finite(db.hydrostatic_stiffness, where, "stiffness");
}

Radiation radiation_at(const Database& db, double w, double U, const InterpolationOptions& o) {
  range_check(db.omegas_rad_s, w, o, ("hydrodynamic database (" + db.label + ")").c_str());
  const Bracket b = speed_bracket(db, U, o);
  const std::size_t j = std::min(b.i + 1, db.speeds.size() - 1);
  Radiation r0 = radiation_one_speed(db, db.speeds[b.i], w);
  if (b.w == 0.0 || j == b.i) return r0;
  Radiation r1 = radiation_one_speed(db, db.speeds[j], w);
  Radiation r;
  r.added_mass = (1 - b.w) * r0.added_mass + b.w * r1.added_mass;
  r.damping = (1 - b.w) * r0.damping + b.w * r1.damping;
  r.viscous_damping = (1 - b.w) * r0.viscous_damping + b.w * r1.viscous_damping;
  return r;
}

Matrix6d added_mass_inf_at(const Database& db, double U, const InterpolationOptions& o) {
  const Bracket b = speed_bracket(db, U, o);
  const std::size_t j = std::min(b.i + 1, db.speeds.size() - 1);
  return (1 - b.w) * db.speeds[b.i].added_mass_inf + b.w * db.speeds[j].added_mass_inf;
}

Matrix6d damping_inf_at(const Database& db, double U, const InterpolationOptions& o) {
  const Bracket b = speed_bracket(db, U, o);
  const std::size_t j = std::min(b.i + 1, db.speeds.size() - 1);
  return (1 - b.w) * db.speeds[b.i].damping_inf + b.w * db.speeds[j].damping_inf;
}

Vector6c excitation_at(const Database& db, Excitation part, double w, double beta, double U,
                       const InterpolationOptions& o) {
  if (db.excitation_omegas_rad_s.empty())
    throw Error("hydrodynamic database (" + db.label + "): no excitation data");
  range_check(db.excitation_omegas_rad_s, w, o,
              ("hydrodynamic database (" + db.label + ") excitation").c_str());
  const Bracket b = speed_bracket(db, U, o);
  const std::size_t j = std::min(b.i + 1, db.speeds.size() - 1);
  Vector6c v0 = exc_speed(db, db.speeds[b.i], part, w, beta);
  if (b.w == 0.0 || j == b.i) return v0;
  return (1 - b.w) * v0 + b.w * exc_speed(db, db.speeds[j], part, w, beta);
}

Matrix6d point_transform(const Eigen::Vector3d& d) {
  Matrix6d t = Matrix6d::Identity();
  t.block<3, 3>(0, 3) = -skew(d);
  return t;
}

Matrix6d matrix_to_g(const Matrix6d& m, const Eigen::Vector3d& d) {
  const Matrix6d t = point_transform(d);
  return t.transpose() * m * t;
}

Vector6c excitation_to_g(const Vector6c& x, const Eigen::Vector3d& d, double k, double beta) {
  // τ_G = Tᵀ τ_P: force unchanged, M_G = M_P + d × F. Phase: the incident elevation is
  // η(x) ∝ e^{−ik(x cosβ + y sinβ)} (WAMIT, e^{iωt}), so η_P = η_G e^{−ik(d·e_β)} with
  // d = p_P − p_G, and F = X_P η_P = X_P e^{−ik(d·e_β)} η_G.
  const Matrix6d tt = point_transform(d).transpose();
  const double s = k * (d.x() * std::cos(beta) + d.y() * std::sin(beta));
  const std::complex<double> ph = std::polar(1.0, -s);
  Vector6c out = tt.cast<std::complex<double>>() * x;
  return out * ph;
}

void transform_to_g(Database& db, const Eigen::Vector3d& d) {
  if (d.squaredNorm() == 0.0) return;
  for (SpeedData& s : db.speeds) {
    for (auto& m : s.added_mass) m = matrix_to_g(m, d);
    for (auto& m : s.damping) m = matrix_to_g(m, d);
    for (auto& m : s.viscous_damping) m = matrix_to_g(m, d);
    s.added_mass_inf = matrix_to_g(s.added_mass_inf, d);
    s.damping_inf = matrix_to_g(s.damping_inf, d);
    if (s.has_added_mass_zero && !s.added_mass_zero_undefined.empty()) {
      // the moved entries would mix in the ones that do not exist
      s.has_added_mass_zero = false;
      s.added_mass_zero = Matrix6d::Zero();
      s.added_mass_zero_undefined.clear();
      db.warnings.push_back(
          "A(0) dropped: it has entries that do not exist (finite depth), which a move of the "
          "reference point would mix into the others");
    }
    if (s.has_added_mass_zero) s.added_mass_zero = matrix_to_g(s.added_mass_zero, d);
    for (auto* tab : {&s.froude_krylov, &s.scattered})
      for (std::size_t h = 0; h < tab->size(); ++h)
        for (std::size_t k = 0; k < (*tab)[h].size(); ++k) {
          const double kk =
              ocean::wavenumber(db.excitation_omegas_rad_s[k], db.depth_m, db.gravity_m_s2);
          (*tab)[h][k] = excitation_to_g((*tab)[h][k], d, kk, db.headings_rad[h]);
        }
    // mean drift (real, no phase): the same force, the moment about G, M_G = M_P + d × F
    for (auto* tab : {&s.drift_far_field, &s.drift_near_field, &s.drift_far_field_fixed,
                      &s.drift_near_field_fixed})
      for (auto& row : *tab)
        for (Vector6d& f : row) f.tail<3>() += d.cross(Eigen::Vector3d(f.head<3>()));
  }
  if (db.has_hydrostatic_stiffness)
    db.hydrostatic_stiffness = matrix_to_g(db.hydrostatic_stiffness, d);
}

const char* method_name(Method m) {
  switch (m) {
    case Method::kConstantEstimate:
      return "constant estimates";
    case Method::kImported:
      return "imported database";
    case Method::kStripTheory:
      return "strip theory";
    case Method::kAnalytic:
      return "analytic data";
    case Method::kPanelMethod:
      return "panel method";
  }
  return "?";
}

Matrix6d equivalent_viscous_damping(const Database& db, double U, const Matrix6d& M) {
  bool any = false;
  for (const auto& sd : db.speeds) any = any || !sd.viscous_damping.empty();
  if (!any || !db.has_hydrostatic_stiffness || db.omegas_rad_s.empty()) return Matrix6d::Zero();
  const double C44 = db.hydrostatic_stiffness(3, 3);
  if (!(C44 > 0.0)) return Matrix6d::Zero();
  InterpolationOptions o;
  o.hold_speed = true;
  const double w_lo = db.omegas_rad_s.front(), w_hi = db.omegas_rad_s.back();
  // ω₄ = √(C44 / (M44 + A44(ω₄))), from A(∞); A44 varies slowly, a few iterations converge
  double w = std::sqrt(C44 / (M(3, 3) + added_mass_inf_at(db, U, o)(3, 3)));
  for (int k = 0; k < 8; ++k) {
    w = std::clamp(w, w_lo, w_hi);
    w = std::sqrt(C44 / (M(3, 3) + radiation_at(db, w, U, o).added_mass(3, 3)));
  }
  return radiation_at(db, std::clamp(w, w_lo, w_hi), U, o).viscous_damping;
}

}  // namespace seaway::hydro
