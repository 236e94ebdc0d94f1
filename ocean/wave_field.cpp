#include "ocean/wave_field.h"

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "core/cpu.h"
#include "core/error.h"
#include "core/text.h"
#include "core/thread_pool.h"
#include "ocean/wave_kernel.h"

namespace seaway::ocean {

double WaveComponent::kx() const { return k_rad_m * std::sin(direction_rad); }
double WaveComponent::ky() const { return k_rad_m * std::cos(direction_rad); }

namespace {

// Portable double-precision reference of the kernel sums (also the non-AVX2 fallback).
template <int NC, int NS>
void wave_sums_scalar(const detail::KernelView& k, const double* x, const double* y, std::size_t n,
                      double t, const float* const* wc, const float* const* ws, double* const* oc,
                      double* const* os) {
  for (std::size_t p = 0; p < n; ++p) {
    double sc[NC > 0 ? NC : 1] = {};
    double ss[NS > 0 ? NS : 1] = {};
    for (std::size_t i = 0; i < k.n_real; ++i) {
      const double psi = k.kx[i] * x[p] + k.ky[i] * y[p] - k.omega[i] * t + k.phase[i];
      if constexpr (NC > 0) {
        const double c = std::cos(psi);
        for (int j = 0; j < NC; ++j) sc[j] += wc[j][i] * c;
      }
      if constexpr (NS > 0) {
        const double s = std::sin(psi);
        for (int j = 0; j < NS; ++j) ss[j] += ws[j][i] * s;
      }
    }
    for (int j = 0; j < NC; ++j) oc[j][p] = sc[j];
    for (int j = 0; j < NS; ++j) os[j][p] = ss[j];
  }
}

template <int NC, int NS>
void wave_sums(bool simd, const detail::KernelView& k, const double* x, const double* y,
               std::size_t n, double t, const float* const* wc, const float* const* ws,
               double* const* oc, double* const* os) {
  if (simd && core::cpu_has_avx2_fma()) {
    detail::wave_sums_avx2<NC, NS>(k, x, y, n, t, wc, ws, oc, os);
  } else {
    wave_sums_scalar<NC, NS>(k, x, y, n, t, wc, ws, oc, os);
  }
}

// Vertical profiles of linear theory at stretched depth zs ∈ [−h, 0], written with
// exponentials so that large k h neither overflows nor loses precision:
//   Zp = cosh(k(zs+h))/cosh(kh)  (pressure), Zu = cosh(k(zs+h))/sinh(kh) (horizontal velocity),
//   Zw = sinh(k(zs+h))/sinh(kh)  (vertical velocity); all → e^{k zs} in deep water.
struct Profiles {
  double p, u, w;
};
Profiles profiles(double k, double zs, double h) {
  const double e = std::exp(k * zs);
  if (!std::isfinite(h) || k * h > 40.0) return {e, e, e};
  const double b = std::exp(-2.0 * k * (zs + h));
  const double c = std::exp(-2.0 * k * h);
  return {e * (1.0 + b) / (1.0 + c), e * (1.0 + b) / (1.0 - c), e * (1.0 - b) / (1.0 - c)};
}

}  // namespace

WaveField::WaveField(std::vector<WaveComponent> components, WaveFieldOptions opts)
    : components_(std::move(components)), opts_(opts) {
  static std::atomic<std::uint64_t> serials{0};
  serial_ = ++serials;
  if (!(opts_.depth_m > 0.0))
    throw Error("depth_m: must be > 0 (or absent for deep water), got " + num(opts_.depth_m));
  if (!(std::isfinite(opts_.gravity_m_s2) && opts_.gravity_m_s2 > 0.0))
    throw Error("gravity_m_s2: must be a positive finite number, got " + num(opts_.gravity_m_s2));
  if (!(std::isfinite(opts_.density_kg_m3) && opts_.density_kg_m3 > 0.0))
    throw Error("density_kg_m3: must be a positive finite number, got " + num(opts_.density_kg_m3));
  if (!(std::isfinite(opts_.ramp_s) && opts_.ramp_s >= 0.0))
    throw Error("ramp_s: must be a finite number >= 0, got " + num(opts_.ramp_s));
  if (opts_.ramp_s > 0.0 && opts_.gerstner_steepness > 0.0)
    throw Error("ramp_s: a ramp is not supported with a Gerstner surface");
  if (!(opts_.gerstner_steepness >= 0.0 && opts_.gerstner_steepness <= 1.0))
    throw Error("gerstner_steepness: must be in [0, 1], got " + num(opts_.gerstner_steepness));
  double sum_ak = 0.0;
  for (std::size_t i = 0; i < components_.size(); ++i) {
    auto& c = components_[i];
    const std::string where = "component " + std::to_string(i) + ": ";
    if (!(std::isfinite(c.amplitude_m) && c.amplitude_m >= 0.0))
      throw Error(where + "amplitude_m: must be finite and >= 0, got " + num(c.amplitude_m));
    if (!(std::isfinite(c.omega_rad_s) && c.omega_rad_s > 0.0))
      throw Error(where + "omega_rad_s: must be finite and > 0, got " + num(c.omega_rad_s));
    if (!std::isfinite(c.direction_rad)) throw Error(where + "direction: must be finite");
    if (!std::isfinite(c.phase_rad)) throw Error(where + "phase: must be finite");
    if (!(std::isfinite(c.bandwidth_rad_s) && c.bandwidth_rad_s >= 0.0))
      throw Error(where + "bandwidth_rad_s: must be finite and >= 0");
    c.k_rad_m = wavenumber(c.omega_rad_s, opts_.depth_m, opts_.gravity_m_s2);
    max_crest_ += c.amplitude_m;
    sum_ak += c.amplitude_m * c.k_rad_m;
    max_rate_ += c.amplitude_m * c.omega_rad_s;
  }
  max_slope_ = sum_ak;
  // Finite depth: the sea bed must stay under water in the troughs. The trough depth is the
  // amplitude of a single component, and for several components their significant amplitude
  // Hs/2 = 2 √m0 (m0 = Σ a²/2), at most the bound Σ a. Linear theory needs depth ≫ amplitude;
  // this rejects only what cannot be a sea at all (depth 0.01 m under H 0.5 m waves).
  if (!deep() && !components_.empty()) {
    double m0 = 0.0, amax = 0.0;
    for (const auto& c : components_) {
      m0 += 0.5 * c.amplitude_m * c.amplitude_m;
      amax = std::max(amax, c.amplitude_m);
    }
    const double trough =
        components_.size() == 1 ? amax : std::max(amax, std::min(max_crest_, 2.0 * std::sqrt(m0)));
    if (!(opts_.depth_m > trough))
      throw Error("depth_m: " + num(opts_.depth_m) + " m is not deeper than the wave trough (" +
                  num(trough) + " m below the mean level): the sea bed would fall dry");
  }
  if (opts_.gerstner_steepness * sum_ak >= 1.0) {
    throw Error("gerstner_steepness: Q·Σak = " + num(opts_.gerstner_steepness * sum_ak) +
                " >= 1, the surface would fold; use at most " + num(0.95 / sum_ak));
  }

  // kernel arrays, padded to a multiple of 8 with zero weights
  const std::size_t n = components_.size();
  const std::size_t np = (n + 7) / 8 * 8;
  Kernel& K = kernel_;
  K.n = np;
  for (auto* v : {&K.kx, &K.ky, &K.omega, &K.phase}) v->assign(np, 0.0);
  for (auto* v : {&K.a, &K.akx, &K.aky, &K.qadx, &K.qady, &K.qadxkx, &K.qadxky, &K.qadyky, &K.k,
                  &K.awx, &K.awy, &K.aw, &K.aw2x, &K.aw2y, &K.aw2, &K.kh2, &K.ip, &K.iu})
    v->assign(np, 0.0f);
  const double Q = opts_.gerstner_steepness;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& c = components_[i];
    const double dx = std::sin(c.direction_rad), dy = std::cos(c.direction_rad);
    const double kx = c.k_rad_m * dx, ky = c.k_rad_m * dy, a = c.amplitude_m;
    K.kx[i] = kx;
    K.ky[i] = ky;
    K.omega[i] = c.omega_rad_s;
    K.phase[i] = std::remainder(c.phase_rad, kTwoPi);
    K.a[i] = static_cast<float>(a);
    K.akx[i] = static_cast<float>(-a * kx);
    K.aky[i] = static_cast<float>(-a * ky);
    K.qadx[i] = static_cast<float>(Q * a * dx);
    K.qady[i] = static_cast<float>(Q * a * dy);
    K.qadxkx[i] = static_cast<float>(Q * a * dx * kx);
    K.qadxky[i] = static_cast<float>(Q * a * dx * ky);
    K.qadyky[i] = static_cast<float>(Q * a * dy * ky);
    const double k = c.k_rad_m, w = c.omega_rad_s;
    K.k[i] = static_cast<float>(k);
    K.awx[i] = static_cast<float>(a * w * dx);
    K.awy[i] = static_cast<float>(a * w * dy);
    K.aw[i] = static_cast<float>(a * w);
    K.aw2x[i] = static_cast<float>(a * w * w * dx);
    K.aw2y[i] = static_cast<float>(a * w * w * dy);
    K.aw2[i] = static_cast<float>(a * w * w);
    if (!deep()) {
      // profiles with exponentials (see profiles()): kh > 40 is deep water to float precision
      const double kh = std::min(k * opts_.depth_m, 40.0), c2 = std::exp(-2.0 * kh);
      K.kh2[i] = static_cast<float>(2.0 * k * opts_.depth_m);
      K.ip[i] = static_cast<float>(1.0 / (1.0 + c2));
      K.iu[i] = static_cast<float>(1.0 / (1.0 - c2));
    }
  }
}

double WaveField::ramp(double t) const {
  const double T = opts_.ramp_s;
  if (T <= 0.0 || t >= T) return 1.0;
  if (t <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(kPi * t / T));
}

double WaveField::ramp_rate(double t) const {
  const double T = opts_.ramp_s;
  if (T <= 0.0 || t >= T || t <= 0.0) return 0.0;
  return 0.5 * kPi / T * std::sin(kPi * t / T);
}

bool WaveField::deep() const { return !std::isfinite(opts_.depth_m); }

bool WaveField::simd_available() { return core::cpu_has_avx2_fma(); }

SeaSummary WaveField::summary() const {
  SeaSummary s;
  double m1 = 0.0, m2 = 0.0, best = -1.0;
  bool all_banded = !components_.empty();
  for (const auto& c : components_) all_banded = all_banded && c.bandwidth_rad_s > 0.0;
  for (const auto& c : components_) {
    const double e = 0.5 * c.amplitude_m * c.amplitude_m;
    s.m0_m2 += e;
    m1 += e * c.omega_rad_s;
    m2 += e * c.omega_rad_s * c.omega_rad_s;
    const double density = all_banded ? e / c.bandwidth_rad_s : e;
    if (density > best) {
      best = density;
      s.tp_s = c.period_s();
    }
  }
  s.hs_m = 4.0 * std::sqrt(s.m0_m2);
  if (s.m0_m2 > 0.0) {
    s.tz_s = kTwoPi * std::sqrt(s.m0_m2 / m2);
    s.tm01_s = kTwoPi * s.m0_m2 / m1;
  }
  s.max_crest_m = max_crest_;
  return s;
}

// ---------------------------------------------------------------------------------------------
// scalar queries

Eigen::Vector2d WaveField::undisplaced(double x, double y, double t) const {
  const double Q = opts_.gerstner_steepness;
  if (Q == 0.0) return {x, y};
  // Fixed point X = x + Q Σ a d sin ψ(X); contraction factor Q Σ a k < 1 (checked at load).
  Eigen::Vector2d X(x, y);
  for (int it = 0; it < 100; ++it) {
    double sx = 0.0, sy = 0.0;
    for (const auto& c : components_) {
      const double dx = std::sin(c.direction_rad), dy = std::cos(c.direction_rad);
      const double psi = c.k_rad_m * (dx * X.x() + dy * X.y()) - c.omega_rad_s * t + c.phase_rad;
      const double s = std::sin(psi);
      sx += c.amplitude_m * dx * s;
      sy += c.amplitude_m * dy * s;
    }
    const Eigen::Vector2d next(x + Q * sx, y + Q * sy);
    const double step = (next - X).norm();
    X = next;
    if (step < 1e-12 * (1.0 + std::abs(x) + std::abs(y))) break;
  }
  return X;
}

Eigen::Vector3d WaveField::surface_point(double X, double Y, double t) const {
  const double Q = opts_.gerstner_steepness;
  double px = X, py = Y, eta = 0.0;
  for (const auto& c : components_) {
    const double dx = std::sin(c.direction_rad), dy = std::cos(c.direction_rad);
    const double psi = c.k_rad_m * (dx * X + dy * Y) - c.omega_rad_s * t + c.phase_rad;
    eta += c.amplitude_m * std::cos(psi);
    px -= Q * c.amplitude_m * dx * std::sin(psi);
    py -= Q * c.amplitude_m * dy * std::sin(psi);
  }
  return {px, py, eta};
}

double WaveField::elevation(double x, double y, double t) const {
  const Eigen::Vector2d X = undisplaced(x, y, t);
  double eta = 0.0;
  for (const auto& c : components_) {
    const double psi = c.kx() * X.x() + c.ky() * X.y() - c.omega_rad_s * t + c.phase_rad;
    eta += c.amplitude_m * std::cos(psi);
  }
  return ramp(t) * eta;
}

Eigen::Vector2d WaveField::slope(double x, double y, double t) const {
  const Eigen::Vector2d X = undisplaced(x, y, t);
  const double Q = opts_.gerstner_steepness;
  Eigen::Vector2d g_X = Eigen::Vector2d::Zero();    // ∂η/∂X
  Eigen::Matrix2d J = Eigen::Matrix2d::Identity();  // ∂x/∂X of the Gerstner map
  for (const auto& c : components_) {
    const double kx = c.kx(), ky = c.ky();
    const double psi = kx * X.x() + ky * X.y() - c.omega_rad_s * t + c.phase_rad;
    const double s = std::sin(psi), co = std::cos(psi), a = c.amplitude_m;
    g_X += Eigen::Vector2d(-a * kx * s, -a * ky * s);
    if (Q > 0.0) {
      const double dx = std::sin(c.direction_rad), dy = std::cos(c.direction_rad);
      J(0, 0) -= Q * a * dx * kx * co;
      J(0, 1) -= Q * a * dx * ky * co;
      J(1, 0) -= Q * a * dy * kx * co;
      J(1, 1) -= Q * a * dy * ky * co;
    }
  }
  if (Q == 0.0) return ramp(t) * g_X;
  // η(x) = η(X(x)): ∇_x η = J^{-T} ∇_X η
  return J.transpose().inverse() * g_X;
}

Eigen::Vector3d WaveField::normal(double x, double y, double t) const {
  const Eigen::Vector2d s = slope(x, y, t);
  return Eigen::Vector3d(-s.x(), -s.y(), 1.0).normalized();
}

double WaveField::stretched_z(double z, double eta) const {
  // Wheeler (1970): z' = h (z − η)/(h + η); deep water z' = z − η. Clamped to [−h, 0].
  double zs = deep() ? z - eta : opts_.depth_m * (z - eta) / (opts_.depth_m + eta);
  zs = std::min(zs, 0.0);
  if (!deep()) zs = std::max(zs, -opts_.depth_m);
  return zs;
}

// The scalar reference of the kinematics query (formulas: ocean/wave_kinematics.h). Gerstner
// fields: η, ∇η of the displaced surface; the phases of the sub-surface sums at the undisplaced
// position X.
WaveField::PointKinematics WaveField::point_kinematics(double x, double y, double z, double t,
                                                       bool want_slope, bool sub) const {
  PointKinematics o;
  o.eta = elevation(x, y, t);
  if (want_slope) {
    const Eigen::Vector2d s = slope(x, y, t);
    o.slope_x = s.x();
    o.slope_y = s.y();
  }
  if (!sub) return o;
  const Eigen::Vector2d X = undisplaced(x, y, t);
  const double zs = stretched_z(z, o.eta);
  double dyn = 0.0;
  Eigen::Vector3d v = Eigen::Vector3d::Zero(), acc = Eigen::Vector3d::Zero();
  for (const auto& c : components_) {
    const double dx = std::sin(c.direction_rad), dy = std::cos(c.direction_rad);
    const double psi = c.k_rad_m * (dx * X.x() + dy * X.y()) - c.omega_rad_s * t + c.phase_rad;
    const double cp = std::cos(psi), sp = std::sin(psi);
    const Profiles zp = profiles(c.k_rad_m, zs, opts_.depth_m);
    const double aw = c.amplitude_m * c.omega_rad_s, aw2 = aw * c.omega_rad_s;
    // p: Σ a Zp cos ψ; u = a ω Zu cos ψ d, w = a ω Zw sin ψ (potential φ = (a g/ω) Zp sin ψ);
    // ∂u/∂t = a ω² Zu sin ψ d, ∂w/∂t = −a ω² Zw cos ψ
    dyn += c.amplitude_m * zp.p * cp;
    const double uh = aw * zp.u * cp, ah = aw2 * zp.u * sp;
    v += Eigen::Vector3d(uh * dx, uh * dy, aw * zp.w * sp);
    acc += Eigen::Vector3d(ah * dx, ah * dy, -aw2 * zp.w * cp);
  }
  const double r = ramp(t), rr = ramp_rate(t);
  o.u = r * v;
  o.a = r * acc + rr * v;  // ∂(r u)/∂t = r ∂u/∂t + ṙ u
  // p = ρ g [r Σ a Zp(z') cos ψ − z] (shared/reference/README.md); 0 at and above the surface
  o.p = z < o.eta ? opts_.density_kg_m3 * opts_.gravity_m_s2 * (r * dyn - z) : 0.0;
  return o;
}

Eigen::Vector3d WaveField::velocity(const Eigen::Vector3d& p, double t) const {
  return point_kinematics(p.x(), p.y(), p.z(), t, false, true).u;
}

Eigen::Vector3d WaveField::acceleration(const Eigen::Vector3d& p, double t) const {
  return point_kinematics(p.x(), p.y(), p.z(), t, false, true).a;
}

double WaveField::pressure(const Eigen::Vector3d& p, double t) const {
  return point_kinematics(p.x(), p.y(), p.z(), t, false, true).p;
}

void WaveField::kinematics_reference(const KinematicsBatch& b, double t) const {
  const bool sub = b.u || b.ax || b.p;
  SEAWAY_CHECK(b.x && b.y && (!sub || b.z), "kinematics: x, y (and z) needed");
  for (std::size_t i = 0; i < b.n; ++i) {
    const PointKinematics o =
        point_kinematics(b.x[i], b.y[i], sub ? b.z[i] : 0.0, t, b.slope_x != nullptr, sub);
    if (b.eta) b.eta[i] = o.eta;
    if (b.slope_x) {
      b.slope_x[i] = o.slope_x;
      b.slope_y[i] = o.slope_y;
    }
    if (b.u) {
      b.u[i] = o.u.x();
      b.v[i] = o.u.y();
      b.w[i] = o.u.z();
    }
    if (b.ax) {
      b.ax[i] = o.a.x();
      b.ay[i] = o.a.y();
      b.az[i] = o.a.z();
    }
    if (b.p) b.p[i] = o.p;
  }
}

// ---------------------------------------------------------------------------------------------
// batched queries

template <class F>
void WaveField::for_chunks(std::size_t n, const BatchOptions& opts, std::size_t cost, F&& f) const {
  // below ~64k point·components the hand-off costs more than it saves
  ThreadPool& pool = opts.pool ? *opts.pool : ThreadPool::shared();
  if (opts.parallel && n > 1 && n * std::max<std::size_t>(cost, 1) >= 65536 && pool.size() > 1) {
    pool.parallel_for(n, f);
  } else {
    f(std::size_t{0}, n);
  }
}

namespace {
detail::KernelView view(const WaveField::Kernel& K, std::size_t n_real) {
  return {K.n, n_real, K.kx.data(), K.ky.data(), K.omega.data(), K.phase.data()};
}
}  // namespace

void WaveField::invert_gerstner(bool simd, const detail::KernelView& kv, double x, double y,
                                double t, double& X, double& Y) const {
  // fixed point X = x + Σ Q a d sin ψ(X); contraction Q Σ a k < 1 (checked at construction)
  const float* wd[2] = {kernel_.qadx.data(), kernel_.qady.data()};
  X = x;
  Y = y;
  for (int it = 0; it < 60; ++it) {
    double sx, sy;
    double* os[2] = {&sx, &sy};
    wave_sums<0, 2>(simd, kv, &X, &Y, 1, t, nullptr, wd, nullptr, os);
    const double step = std::abs(x + sx - X) + std::abs(y + sy - Y);
    X = x + sx;
    Y = y + sy;
    if (step < 1e-7 * (1.0 + max_crest_)) break;
  }
}

void WaveField::sample_elevation(std::span<const double> x, std::span<const double> y, double t,
                                 std::span<double> eta, const BatchOptions& opts) const {
  SEAWAY_CHECK(x.size() == y.size() && x.size() == eta.size(), "span sizes differ");
  const detail::KernelView kv = view(kernel_, components_.size());
  const float* wa[1] = {kernel_.a.data()};
  const bool gerstner = opts_.gerstner_steepness > 0.0;
  const double r = ramp(t);
  for_chunks(x.size(), opts, kernel_.n * (gerstner ? 8 : 1), [&](std::size_t b, std::size_t e) {
    if (!gerstner) {
      double* oc[1] = {eta.data() + b};
      wave_sums<1, 0>(opts.simd, kv, x.data() + b, y.data() + b, e - b, t, wa, nullptr, oc,
                      nullptr);
      if (r != 1.0)
        for (std::size_t i = b; i < e; ++i) eta[i] *= r;
      return;
    }
    for (std::size_t p = b; p < e; ++p) {
      double X, Y;
      invert_gerstner(opts.simd, kv, x[p], y[p], t, X, Y);
      double* oc[1] = {&eta[p]};
      wave_sums<1, 0>(opts.simd, kv, &X, &Y, 1, t, wa, nullptr, oc, nullptr);
    }
  });
}

void WaveField::sample_surface(std::span<const double> x, std::span<const double> y, double t,
                               std::span<double> eta, std::span<double> slope_x,
                               std::span<double> slope_y, const BatchOptions& opts) const {
  SEAWAY_CHECK(x.size() == y.size() && x.size() == eta.size() && x.size() == slope_x.size() &&
                   x.size() == slope_y.size(),
               "span sizes differ");
  const detail::KernelView kv = view(kernel_, components_.size());
  const bool gerstner = opts_.gerstner_steepness > 0.0;
  const float* wa[1] = {kernel_.a.data()};
  const float* wg[2] = {kernel_.akx.data(), kernel_.aky.data()};
  const float* wj[4] = {kernel_.a.data(), kernel_.qadxkx.data(), kernel_.qadxky.data(),
                        kernel_.qadyky.data()};
  const double r = ramp(t);
  for_chunks(x.size(), opts, kernel_.n * (gerstner ? 8 : 2), [&](std::size_t b, std::size_t e) {
    if (!gerstner) {
      double* oc[1] = {eta.data() + b};
      double* os[2] = {slope_x.data() + b, slope_y.data() + b};
      wave_sums<1, 2>(opts.simd, kv, x.data() + b, y.data() + b, e - b, t, wa, wg, oc, os);
      if (r != 1.0)
        for (std::size_t i = b; i < e; ++i) {
          eta[i] *= r;
          slope_x[i] *= r;
          slope_y[i] *= r;
        }
      return;
    }
    for (std::size_t p = b; p < e; ++p) {
      double X, Y;
      invert_gerstner(opts.simd, kv, x[p], y[p], t, X, Y);
      double c[4], s[2];
      double* oc[4] = {&c[0], &c[1], &c[2], &c[3]};
      double* os[2] = {&s[0], &s[1]};
      wave_sums<4, 2>(opts.simd, kv, &X, &Y, 1, t, wj, wg, oc, os);
      eta[p] = c[0];
      // J = ∂x/∂X = I − Q Σ a d kᵀ cos ψ (symmetric); ∇_x η = J^{-T} ∇_X η
      const double j00 = 1.0 - c[1], j01 = -c[2], j11 = 1.0 - c[3];
      const double det = j00 * j11 - j01 * j01;
      slope_x[p] = (j11 * s[0] - j01 * s[1]) / det;
      slope_y[p] = (-j01 * s[0] + j00 * s[1]) / det;
    }
  });
}

WaveField::LodLevel WaveField::lod_level(std::span<const double> weights) const {
  SEAWAY_CHECK(weights.size() == components_.size(), "one weight per component");
  LodLevel L;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    SEAWAY_CHECK(weights[i] >= 0.0 && weights[i] <= 1.0, "LOD weight outside [0, 1]");
    if (weights[i] > 0.0) L.count = i + 1;
  }
  L.padded = (L.count + 7) / 8 * 8;
  L.a.assign(L.padded, 0.0f);
  L.akx.assign(L.padded, 0.0f);
  L.aky.assign(L.padded, 0.0f);
  for (std::size_t i = 0; i < L.count; ++i) {
    const double w = weights[i];
    const double a = components_[i].amplitude_m;
    L.a[i] = static_cast<float>(w * a);
    L.akx[i] = static_cast<float>(-w * a * kernel_.kx[i]);
    L.aky[i] = static_cast<float>(-w * a * kernel_.ky[i]);
  }
  return L;
}

void WaveField::sample_surface(std::span<const double> x, std::span<const double> y, double t,
                               const LodLevel& level, std::span<double> eta,
                               std::span<double> slope_x, std::span<double> slope_y,
                               const BatchOptions& opts) const {
  SEAWAY_CHECK(x.size() == y.size() && x.size() == eta.size() && x.size() == slope_x.size() &&
                   x.size() == slope_y.size(),
               "span sizes differ");
  SEAWAY_CHECK(opts_.gerstner_steepness == 0.0, "LOD queries are for the linear surface");
  SEAWAY_CHECK(level.count <= components_.size() && level.padded <= kernel_.n &&
                   level.a.size() == level.padded && level.akx.size() == level.padded &&
                   level.aky.size() == level.padded,
               "LodLevel does not belong to this field");
  // the kernel reads kx, ky, ω, φ of this field up to level.padded (≤ kernel_.n, zero-padded)
  const detail::KernelView kv{level.padded,      level.count,          kernel_.kx.data(),
                              kernel_.ky.data(), kernel_.omega.data(), kernel_.phase.data()};
  const float* wa[1] = {level.a.data()};
  const float* wg[2] = {level.akx.data(), level.aky.data()};
  const double r = ramp(t);
  for_chunks(x.size(), opts, level.padded * 2, [&](std::size_t b, std::size_t e) {
    double* oc[1] = {eta.data() + b};
    double* os[2] = {slope_x.data() + b, slope_y.data() + b};
    wave_sums<1, 2>(opts.simd, kv, x.data() + b, y.data() + b, e - b, t, wa, wg, oc, os);
    if (r != 1.0)
      for (std::size_t i = b; i < e; ++i) {
        eta[i] *= r;
        slope_x[i] *= r;
        slope_y[i] *= r;
      }
  });
}

WaveField WaveField::sorted_by_wavelength() const {
  std::vector<WaveComponent> sorted = components_;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const WaveComponent& a, const WaveComponent& b) {
                     return a.k_rad_m < b.k_rad_m;  // longer wave = smaller k
                   });
  return WaveField(std::move(sorted), opts_);
}

void WaveField::sample_pressure(std::span<const double> x, std::span<const double> y,
                                std::span<const double> z, double t, std::span<double> p,
                                const BatchOptions& opts) const {
  SEAWAY_CHECK(x.size() == y.size() && x.size() == z.size() && x.size() == p.size(),
               "span sizes differ");
  KinematicsBatch b;
  b.n = x.size();
  b.x = x.data();
  b.y = y.data();
  b.z = z.data();
  b.p = p.data();
  kinematics(b, t, opts);
}

void WaveField::kinematics(const KinematicsBatch& b, double t, const BatchOptions& opts) const {
  const bool sub = b.u || b.ax || b.p;
  SEAWAY_CHECK(b.x && b.y && (!sub || b.z), "kinematics: x, y (and z) needed");
  SEAWAY_CHECK(
      !b.slope_x == !b.slope_y && !b.u == !b.v && !b.u == !b.w && !b.ax == !b.ay && !b.ax == !b.az,
      "kinematics: slope, velocity and acceleration are all components or none");
  const bool simd = opts.simd && core::cpu_has_avx2_fma() && opts_.gerstner_steepness == 0.0;
  detail::KinematicsView kv;
  if (simd) {
    const Kernel& K = kernel_;
    kv.n = components_.size();
    kv.kx = K.kx.data();
    kv.ky = K.ky.data();
    kv.omega = K.omega.data();
    kv.phase = K.phase.data();
    kv.a = K.a.data();
    kv.akx = K.akx.data();
    kv.aky = K.aky.data();
    kv.k = K.k.data();
    kv.awx = K.awx.data();
    kv.awy = K.awy.data();
    kv.aw = K.aw.data();
    kv.aw2x = K.aw2x.data();
    kv.aw2y = K.aw2y.data();
    kv.aw2 = K.aw2.data();
    kv.kh2 = K.kh2.data();
    kv.ip = K.ip.data();
    kv.iu = K.iu.data();
    kv.deep = deep();
    kv.depth = opts_.depth_m;
    kv.rho_g = opts_.density_kg_m3 * opts_.gravity_m_s2;
    kv.ramp = ramp(t);
    kv.ramp_rate = ramp_rate(t);
  }
  const std::size_t cost = kernel_.n * (sub ? 6 : 2);
  for_chunks(b.n, opts, cost, [&](std::size_t lo, std::size_t hi) {
    auto at = [lo](auto* p) { return p ? p + lo : p; };
    KinematicsBatch part;
    part.n = hi - lo;
    part.x = at(b.x);
    part.y = at(b.y);
    part.z = at(b.z);
    part.eta = at(b.eta);
    part.slope_x = at(b.slope_x);
    part.slope_y = at(b.slope_y);
    part.u = at(b.u);
    part.v = at(b.v);
    part.w = at(b.w);
    part.ax = at(b.ax);
    part.ay = at(b.ay);
    part.az = at(b.az);
    part.p = at(b.p);
    if (simd)
      detail::kinematics_avx2(kv, t, part);
    else
      kinematics_reference(part, t);
  });
}

}  // namespace seaway::ocean
