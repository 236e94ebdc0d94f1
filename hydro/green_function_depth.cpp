// The finite-depth free-surface Green function (hydro/green_function_depth.h): formulas and
// sources there.
#include "hydro/green_function_depth.h"

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.h"
#include "hydro/green_function.h"
#include "ocean/dispersion.h"

namespace seaway::hydro {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr int kNodes = 10;          // Gauss–Legendre points per panel of the integral form
constexpr int kTerms = 24;          // eigenfunction terms of the series (R ≥ h/2)
constexpr double kSwitch = 0.5;     // R/h at which the series takes over
constexpr double kPanelH = 3.0;     // panel width × h of the integral form
constexpr double kTailH = 40.0;     // the integral form's remainder is cut at e^{−40}
constexpr double kDeepPole = 15.0;  // k₀h above which the poles' neighbourhood is negligible

struct Legendre {
  std::array<double, kNodes> x{}, w{};
};
// Golub & Welsch (1969): the Jacobi matrix's eigenvalues (nodes on [−1, 1]) and first components
const Legendre& legendre() {
  static const Legendre r = [] {
    Eigen::Matrix<double, kNodes, kNodes> J = Eigen::Matrix<double, kNodes, kNodes>::Zero();
    for (int i = 1; i < kNodes; ++i) J(i - 1, i) = J(i, i - 1) = i / std::sqrt(4.0 * i * i - 1.0);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kNodes, kNodes>> es(J);
    Legendre q;
    for (int i = 0; i < kNodes; ++i) {
      q.x[i] = es.eigenvalues()[i];
      q.w[i] = 2.0 * es.eigenvectors()(0, i) * es.eigenvectors()(0, i);
    }
    return q;
  }();
  return r;
}

// root of x tan x = −c (c = Kh > 0) on ((n − ½)π, nπ): f(x) = x sin x + c cos x changes sign
// there; safeguarded Newton (bisection when a step leaves the bracket)
double evanescent_root(int n, double c) {
  double lo = (n - 0.5) * kPi, hi = n * kPi;
  auto f = [c](double x) { return x * std::sin(x) + c * std::cos(x); };
  const double flo = f(lo);
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const double fx = f(x);
    if ((fx > 0) == (flo > 0))
      lo = x;
    else
      hi = x;
    const double df = std::sin(x) + x * std::cos(x) - c * std::sin(x);
    double xn = x - fx / df;
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    if (std::abs(xn - x) < 1e-15 * x) return xn;
    x = xn;
  }
  return x;
}

// K₀(x) and K₁(x) together, x ≥ 0.5, from K_ν(x) = ∫₀^∞ e^{−x cosh t} cosh νt dt (A&S 9.6.24)
// by the trapezoidal rule, which converges exponentially for this analytic, doubly-exponentially
// decaying integrand (Trefethen & Weideman 2014, "The exponentially convergent trapezoidal
// rule", SIAM Rev. 56:385, §5): step 0.25 (error e^{−π²/0.25·½} ≈ 1e-17 relative), stopped when
// x cosh t > x + 40. About 5× cheaper than std::cyl_bessel_k for both (the series' cost).
struct BesselK {
  double k0, k1;
};
BesselK bessel_k01(double x) {
  constexpr double dt = 0.25;
  static const std::array<std::pair<double, double>, 64> ch = [] {
    std::array<std::pair<double, double>, 64> c{};
    for (int m = 0; m < 64; ++m) c[m] = {std::cosh(m * dt), std::sinh(m * dt)};
    return c;
  }();
  // e^{x} K_ν(x) = ∫ e^{−x (cosh t − 1)} cosh νt dt: scaled, then e^{−x}
  double s0 = 0.5, s1 = 0.5;
  for (int m = 1; m < 64; ++m) {
    const double a = x * (ch[m].first - 1.0);
    if (a > 40.0) break;
    const double e = std::exp(-a);
    s0 += e;
    s1 += e * ch[m].first;
  }
  const double ex = std::exp(-x) * dt;
  return {s0 * ex, s1 * ex};
}

}  // namespace

FiniteDepthGreen::FiniteDepthGreen(double K, double depth_m) : K_(K), h_(depth_m) {
  SEAWAY_CHECK(K >= 0.0 && depth_m > 0.0 && std::isfinite(depth_m),
               "FiniteDepthGreen: needs K >= 0 and a finite depth > 0");
  inf_ = std::isinf(K);
  static_ = K == 0.0;
  const double h = h_;
  if (static_) {
    // K = 0: the channel between the rigid lid and the seabed, modes cos(nπ(z+h)/h)
    for (int n = 1; n <= kTerms; ++n) {
      kn_.push_back(n * kPi / h);
      cn_.push_back(1.0 / h);
    }
  } else if (inf_) {
    k0_ = std::numeric_limits<double>::infinity();
    for (int n = 1; n <= kTerms; ++n) {
      kn_.push_back((n - 0.5) * kPi / h);
      cn_.push_back(1.0 / h);
    }
  } else {
    // k₀ tanh k₀h = K: ocean's dispersion solver with g = 1, ω = √K
    k0_ = ocean::wavenumber(std::sqrt(K), h, 1.0);
    // C₀ = (k₀² − K²) cosh k₀(z+h) cosh k₀(ζ+h) / (K + h(k₀² − K²)), k₀² − K² = k₀² sech² k₀h
    // (exact, no cancellation when k₀ ≈ K): C₀ = c0 Z(z) Z(ζ), Z = cosh k₀(z+h) / cosh k₀h
    const double e = std::exp(-2.0 * k0_ * h);
    const double sech2 = 4.0 * e / ((1.0 + e) * (1.0 + e));
    c0_ = k0_ * k0_ / (K + h * k0_ * k0_ * sech2);
    for (int n = 1; n <= kTerms; ++n) {
      const double k = evanescent_root(n, K * h) / h;
      kn_.push_back(k);
      cn_.push_back((k * k + K * K) / (h * (k * k + K * K) - K));
    }
  }
  // quadrature of the integral form: geometric panels from min(k₀, 1/h)/2 up to width 3/h,
  // then width 3/h up to L
  L_ = (inf_ || static_ || k0_ * h > kDeepPole) ? kTailH / h
                                                : std::max(kTailH, std::max(k0_, K) * h + 6.0) / h;
  std::vector<double> edges{0.0};
  double w = 0.5 * (inf_ || static_ ? 1.0 / h : std::min(k0_, 1.0 / h));
  while (edges.back() < L_) {
    edges.push_back(std::min(L_, edges.back() + w));
    w = std::min(2.0 * w, kPanelH / h);
    if (edges.back() + 0.25 * w >= L_) edges.back() = L_;  // no sliver at the end
  }
  const Legendre& q = legendre();
  edges_ = edges;
  for (std::size_t p = 0; p + 1 < edges.size(); ++p) {
    const double a = edges[p], b = edges[p + 1];
    for (int i = 0; i < kNodes; ++i) {
      const double k = 0.5 * (a + b) + 0.5 * (b - a) * q.x[i];
      const double bb = std::exp(-2.0 * k * h);
      qk_.push_back(k);
      qw_.push_back(0.5 * (b - a) * q.w[i]);
      qb_.push_back(bb);
      if (static_) {
        // K = 0: (k+K)/Δ → 1/(1 − e^{−2kh}) (≈ 1/2kh at k → 0: subtracted in integral()),
        // (k+K)/(k−K) → 1
        qc1_.push_back(-1.0 / std::expm1(-2.0 * k * h));
        qc2_.push_back(1.0);
      } else if (inf_) {
        // (k+K)/Δ → −1/(1 + e^{−2kh}), (k+K)/(k−K) → −1
        qc1_.push_back(-1.0 / (1.0 + bb));
        qc2_.push_back(-1.0);
      } else {
        qc1_.push_back((k + K) / ((k - K) - (k + K) * bb));
        qc2_.push_back((k + K) / (k - K));
      }
    }
  }
}

double FiniteDepthGreen::vertical(double z) const {
  if (inf_) return 0.0;
  if (static_) return 1.0;
  return vertical_eigenfunction(k0_, h_, z);
}

DepthWaveGreen FiniteDepthGreen::wave(double R, double z, double zeta) const {
  SEAWAY_CHECK(R >= 0.0 && z <= 1e-9 * h_ && zeta <= 1e-9 * h_ && z >= -h_ * (1 + 1e-9) &&
                   zeta >= -h_ * (1 + 1e-9),
               "FiniteDepthGreen::wave: needs R >= 0 and -h <= z, zeta <= 0");
  z = std::clamp(z, -h_, 0.0);
  zeta = std::clamp(zeta, -h_, 0.0);
  return R >= kSwitch * h_ ? series(R, z, zeta) : integral(R, z, zeta);
}

// John's eigenfunction series minus the Rankine parts
DepthWaveGreen FiniteDepthGreen::series(double R, double z, double zeta) const {
  const double h = h_;
  double g = 0.0, gR = 0.0, gz = 0.0, gs = 0.0;  // real parts
  double gi = 0.0, giR = 0.0, giz = 0.0, gis = 0.0;
  if (static_) {
    // the uniform mode: −(2/h) ln(R/h) (its constant fixed by this choice; file comment)
    g = -2.0 / h * std::log(R / h);
    gR = -2.0 / (h * R);
  } else if (!inf_) {
    // −2π C₀ [Y₀(k₀R) + i J₀(k₀R)], C₀ = c0 Z(z) Z(ζ), ∂_z C₀ = C₀ k₀ tanh k₀(z+h)
    const double C0 = c0_ * vertical(z) * vertical(zeta);
    const double x = k0_ * R;
    const double Tz = std::tanh(k0_ * (z + h)), Ts = std::tanh(k0_ * (zeta + h));
    const double y0 = ::y0(x), y1 = ::y1(x), j0 = ::j0(x), j1 = ::j1(x);
    g = -2.0 * kPi * C0 * y0;
    gR = 2.0 * kPi * C0 * k0_ * y1;
    gz = g * k0_ * Tz;
    gs = g * k0_ * Ts;
    gi = -2.0 * kPi * C0 * j0;
    giR = 2.0 * kPi * C0 * k0_ * j1;
    giz = gi * k0_ * Tz;
    gis = gi * k0_ * Ts;
  }
  // 4 Σ Cₙ cos kₙ(z+h) cos kₙ(ζ+h) K₀(kₙR)
  for (std::size_t n = 0; n < kn_.size(); ++n) {
    const double k = kn_[n], x = k * R;
    const BesselK bk = bessel_k01(x);
    const double k0v = bk.k0;
    const double cz = std::cos(k * (z + h)), cs = std::cos(k * (zeta + h));
    const double sz = std::sin(k * (z + h)), ss = std::sin(k * (zeta + h));
    const double c = 4.0 * cn_[n];
    const double t = c * cz * cs * k0v;
    g += t;
    gR -= c * cz * cs * k * bk.k1;
    gz -= c * k * sz * cs * k0v;
    gs -= c * k * cz * ss * k0v;
    if (x > 36.0) break;  // e^{−36}: the rest is below 1e-15 of the leading terms
  }
  // minus 1/r + s/r₁ + 1/r₂ (s = +1, or −1 at K = ∞) and their gradients
  const double s1 = inf_ ? -1.0 : 1.0;
  const double d = z - zeta, v = z + zeta, v2 = z + zeta + 2.0 * h;
  const double r = std::hypot(R, d), r1 = std::hypot(R, v), r2 = std::hypot(R, v2);
  const double r3 = r * r * r, r13 = r1 * r1 * r1, r23 = r2 * r2 * r2;
  g -= 1.0 / r + s1 / r1 + 1.0 / r2;
  gR += R / r3 + s1 * R / r13 + R / r23;
  gz += d / r3 + s1 * v / r13 + v2 / r23;
  gs += -d / r3 + s1 * v / r13 + v2 / r23;
  return {cd(g, gi), cd(gR, giR), cd(gz, giz), cd(gs, gis)};
}

// the deep-water function plus the smooth remainder (file comment)
DepthWaveGreen FiniteDepthGreen::integral(double R, double z, double zeta) const {
  const double h = h_, v = z + zeta;
  // Rem and its derivatives: Σ w [g J₀(kR) − pole parts] + the poles' principal values
  double s = 0.0, sR = 0.0, sz = 0.0, ss = 0.0;
  // residues of the bracket g(k) at k₀ (2C₀) and K (−2K e^{Kv}); of ∂_z g: × k₀ tanh k₀(z+h),
  // × K; J₀ and −k J₁ at the poles
  double r0 = 0.0, rK = 0.0, Tz = 0.0, Ts = 0.0, J00 = 0.0, J10 = 0.0, J0K = 0.0, J1K = 0.0;
  const bool poles = !inf_ && !static_;
  if (poles) {
    r0 = 2.0 * c0_ * vertical(z) * vertical(zeta);
    rK = -2.0 * K_ * std::exp(K_ * v);
    Tz = std::tanh(k0_ * (z + h));
    Ts = std::tanh(k0_ * (zeta + h));
    J00 = ::j0(k0_ * R);
    J10 = -k0_ * ::j1(k0_ * R);
    J0K = ::j0(K_ * R);
    J1K = -K_ * ::j1(K_ * R);
  }
  // the bracket falls as e^{−k(2h − |z − ζ|)}: the panels up to e^{−36} of it (beyond k₀ + 6/h
  // when the poles matter), L the end of the last one
  double kcut = 36.0 / (2.0 * h - std::abs(z - zeta));
  if (poles && k0_ * h <= kDeepPole) kcut = std::max(kcut, std::max(k0_, K_) + 6.0 / h);
  if (static_) kcut = std::max(kcut, 36.0 / h);  // the subtracted (2/kh) e^{−kh}
  std::size_t np = 1;
  while (np + 1 < edges_.size() && edges_[np] < kcut) ++np;
  const double L = edges_[np];
  const std::size_t nq = np * kNodes;
  for (std::size_t i = 0; i < nq; ++i) {
    const double k = qk_[i], b = qb_[i];
    const double p = std::exp(k * z), q = std::exp(k * zeta), pq = p * q;
    // E = pq + b²/(pq) + b p/q + b q/p; ∂_z E/k and ∂_ζ E/k
    const double t1 = b * b / pq, t2 = b * p / q, t3 = b * q / p;
    const double E = pq + t1 + t2 + t3;
    const double Ez = k * (pq - t1 + t2 - t3), Es = k * (pq - t1 - t2 + t3);
    const double gk = qc1_[i] * E - qc2_[i] * pq;
    const double gkz = qc1_[i] * Ez - qc2_[i] * k * pq;
    const double gks = qc1_[i] * Es - qc2_[i] * k * pq;
    const double x = k * R;
    const double j0 = ::j0(x), j1 = -k * ::j1(x);
    double f = gk * j0, fR = gk * j1, fz = gkz * j0, fs = gks * j0;
    if (static_) {
      // the bracket's 2/(kh) at k → 0 taken out as (2/kh) e^{−kh} (no z, ζ dependence)
      const double sub = 2.0 / (k * h) * std::exp(-k * h);
      f -= sub * j0;
      fR -= sub * j1;
    }
    if (poles) {
      const double a0 = 1.0 / (k - k0_), aK = 1.0 / (k - K_);
      f -= r0 * J00 * a0 + rK * J0K * aK;
      fR -= r0 * J10 * a0 + rK * J1K * aK;
      fz -= r0 * k0_ * Tz * J00 * a0 + rK * K_ * J0K * aK;
      fs -= r0 * k0_ * Ts * J00 * a0 + rK * K_ * J0K * aK;
    }
    const double w = qw_[i];
    s += w * f;
    sR += w * fR;
    sz += w * fz;
    ss += w * fs;
  }
  double gi = 0.0, giR = 0.0, giz = 0.0, gis = 0.0;
  double g = s, gR = sR, gz = sz, gs = ss;
  if (static_) {
    // the regularised ∫₀^∞ (2/kh) e^{−kh} J₀(kR) dk with the series' constant: −(2/h) ln((h +
    // √(h² + R²))/h) (file comment)
    const double q = std::sqrt(h * h + R * R);
    g += -2.0 / h * std::log((h + q) / h);
    gR += -2.0 / h * R / (q * (h + q));
  }
  if (poles) {
    // PV∫₀^L dk/(k − a) = ln(|L − a| / a)
    const double l0 = std::log(std::abs(L - k0_) / k0_), lK = std::log(std::abs(L - K_) / K_);
    g += r0 * J00 * l0 + rK * J0K * lK;
    gR += r0 * J10 * l0 + rK * J1K * lK;
    gz += r0 * k0_ * Tz * J00 * l0 + rK * K_ * J0K * lK;
    gs += r0 * k0_ * Ts * J00 * l0 + rK * K_ * J0K * lK;
    // the deep-water wave part (real: 2K F and its derivatives) with K
    const WaveGreen dw = deep_wave_green(K_, R, std::min(v, 0.0));
    g += dw.G.real();
    gR += dw.dG_dR.real();
    gz += dw.dG_dz.real();
    gs += dw.dG_dz.real();
    // −2πi C₀ J₀(k₀R) = −π i r0 J₀(k₀R)
    gi = -kPi * r0 * J00;
    giR = -kPi * r0 * J10;
    giz = gi * k0_ * Tz;
    gis = gi * k0_ * Ts;
  }
  return {cd(g, gi), cd(gR, giR), cd(gz, giz), cd(gs, gis)};
}

}  // namespace seaway::hydro
