// The deep-water free-surface Green function (hydro/green_function.h): formulas and sources there.
#include "hydro/green_function.h"

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace seaway::hydro {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kGamma = 0.57721566490153286061;

// Gauss rules computed once (Golub & Welsch 1969: eigenvalues of the Jacobi matrix)
template <int N>
struct Rule {
  std::array<double, N> x{}, w{};
};

template <int N>
Rule<N> make_laguerre() {
  // Laguerre: a_i = 2i + 1, b_i = i (i ≥ 1), weight ∫ e^{−s} = 1
  Eigen::Matrix<double, N, N> J = Eigen::Matrix<double, N, N>::Zero();
  for (int i = 0; i < N; ++i) {
    J(i, i) = 2.0 * i + 1.0;
    if (i + 1 < N) J(i, i + 1) = J(i + 1, i) = i + 1.0;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> es(J);
  Rule<N> r;
  for (int i = 0; i < N; ++i) {
    r.x[i] = es.eigenvalues()[i];
    r.w[i] = es.eigenvectors()(0, i) * es.eigenvectors()(0, i);
  }
  return r;
}

template <int N>
Rule<N> make_legendre() {
  // Legendre on [−1, 1]: a_i = 0, b_i = i / √(4i² − 1), weight ∫ = 2
  Eigen::Matrix<double, N, N> J = Eigen::Matrix<double, N, N>::Zero();
  for (int i = 1; i < N; ++i) J(i - 1, i) = J(i, i - 1) = i / std::sqrt(4.0 * i * i - 1.0);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> es(J);
  Rule<N> r;
  for (int i = 0; i < N; ++i) {
    r.x[i] = es.eigenvalues()[i];
    r.w[i] = 2.0 * es.eigenvectors()(0, i) * es.eigenvectors()(0, i);
  }
  return r;
}

const Rule<48>& laguerre() {
  static const Rule<48> r = make_laguerre<48>();
  return r;
}
const Rule<32>& legendre() {
  static const Rule<32> r = make_legendre<32>();
  return r;
}

// Bessel J₀, J₁, Y₀, Y₁ from the C library (POSIX j0/j1/y0/y1; glibc's are fdlibm's rational
// and asymptotic approximations, e_j0.c / e_j1.c, within a few ulp by the glibc manual's table
// of known maximum errors): about 3× cheaper per Green function than libstdc++'s
// std::cyl_bessel_j / std::cyl_neumann, whose series took 68 % of an evaluation (perf,
// docs/benchmarks.md "Panel method: symmetry and LAPACK"); the accuracy test is unchanged.
inline double bessel_j0(double x) { return ::j0(x); }
inline double bessel_j1(double x) { return ::j1(x); }
inline double bessel_y0(double x) { return ::y0(x); }
inline double bessel_y1(double x) { return ::y1(x); }

constexpr double kSeriesMax = 12.0;  // Struve power series below, Laguerre integral above

// (π/2) Y₁(x) + 1/x, regular at 0: (x/2)[ln(x/2) + γ − 1/2] + O(x³ ln x) (A&S 9.1.11)
double y1_regular(double x) {
  if (x < 1e-4) return 0.5 * x * (std::log(0.5 * x) + kGamma - 0.5);
  return 0.5 * kPi * bessel_y1(x) + 1.0 / x;
}
// (π/2) Y₀(x) − ln x, regular at 0 (→ γ − ln 2)
double y0_regular(double x) {
  if (x == 0.0) return kGamma - std::log(2.0);
  return 0.5 * kPi * bessel_y0(x) - std::log(x);
}

}  // namespace

// H₀(x) = Σ_k (−1)^k (x/2)^{2k+1} / Γ(k+3/2)²  (A&S 12.1.3); H₀ − Y₀ = (2/π)∫₀^∞ e^{−xt}
// (1+t²)^{−1/2} dt (A&S 12.1.8 with ν = 0), x > 0
double struve_h0(double x) {
  if (x <= kSeriesMax) {
    const double h = 0.5 * x, h2 = h * h;
    double term = h / (0.25 * kPi);  // k = 0: h / Γ(3/2)², Γ(3/2)² = π/4
    double sum = term;
    for (int k = 1; k < 200; ++k) {
      term *= -h2 / ((k + 0.5) * (k + 0.5));
      sum += term;
      if (std::abs(term) < 1e-18 * std::abs(sum) + 1e-300) break;
    }
    return sum;
  }
  const auto& q = laguerre();
  double s = 0.0;
  for (int i = 0; i < 48; ++i) {
    const double t = q.x[i] / x;
    s += q.w[i] / std::sqrt(1.0 + t * t);
  }
  return bessel_y0(x) + (2.0 / kPi) * s / x;
}

// H₁(x) = Σ_k (−1)^k (x/2)^{2k+2} / (Γ(k+3/2) Γ(k+5/2))  (A&S 12.1.3); H₁ − Y₁ = (2x/π)
// ∫₀^∞ e^{−xt} (1+t²)^{1/2} dt (A&S 12.1.8 with ν = 1)
double struve_h1(double x) {
  if (x <= kSeriesMax) {
    const double h = 0.5 * x, h2 = h * h;
    double term = h2 / (0.5 * std::sqrt(kPi) * 0.75 * std::sqrt(kPi));  // Γ(3/2)Γ(5/2) = 3π/8
    double sum = term;
    for (int k = 1; k < 200; ++k) {
      term *= -h2 / ((k + 0.5) * (k + 1.5));
      sum += term;
      if (std::abs(term) < 1e-18 * std::abs(sum) + 1e-300) break;
    }
    return sum;
  }
  const auto& q = laguerre();
  double s = 0.0;
  for (int i = 0; i < 48; ++i) {
    const double t = q.x[i] / x;
    s += q.w[i] * std::sqrt(1.0 + t * t);
  }
  return bessel_y1(x) + (2.0 / kPi) * s;  // (2x/π) · s/x
}

DeepPV deep_pv(double X, double Y) {
  SEAWAY_CHECK(X >= 0.0 && Y >= 0.0 && (X > 0.0 || Y > 0.0),
               "deep_pv: needs X, Y >= 0, not both 0");
  DeepPV out;
  const double r = std::hypot(X, Y);
  const double eY = std::exp(-Y);
  if (X == 0.0) {
    // F(0, Y) = PV∫₀^∞ e^{−Yt}/(t−1) dt = −e^{−Y} Ei(Y)
    out.F = -eY * std::expint(Y);
    out.F_X = 0.0;
  } else if (X <= Y) {
    // Σ_n Jₙ/n!, Jₙ = ∫₀^Y tⁿ/√(X²+t²) dt: J₀ = asinh(Y/X) (its −ln X joins Y₀), J₁ = r − X,
    // n Jₙ = Y^{n−1} r − (n−1) X² J_{n−2}; Dₙ = ∂Jₙ/∂X likewise (D₀ joins Y₁)
    const double X2 = X * X;
    const double J0 = std::asinh(Y / X);
    const double D0 = -Y / (X * r);
    double Jm2 = J0, Dm2 = D0;              // J_{n−2}
    double Jm1 = r - X, Dm1 = X / r - 1.0;  // J_{n−1}
    double sumJ = Jm1, sumD = Dm1;          // n = 1 terms (1/1!)
    double fact = 1.0, ypow = 1.0;          // n!, Y^{n−1}
    for (int n = 2; n < 400; ++n) {
      ypow *= Y;
      fact *= n;
      const double Jn = (ypow * r - (n - 1) * X2 * Jm2) / n;
      const double Dn = (ypow * X / r - (n - 1) * (2.0 * X * Jm2 + X2 * Dm2)) / n;
      const double tJ = Jn / fact, tD = Dn / fact;
      sumJ += tJ;
      sumD += tD;
      Jm2 = Jm1;
      Dm2 = Dm1;
      Jm1 = Jn;
      Dm1 = Dn;
      if (n > Y && std::abs(tJ) < 1e-17 * std::abs(sumJ) && std::abs(tD) < 1e-17 * std::abs(sumD))
        break;
      if (!std::isfinite(fact)) break;
    }
    // F = −e^{−Y}[(π/2)(H₀ + Y₀) + J₀ + Σ_{n≥1}], (π/2)Y₀ + J₀ = y0_regular + ln(Y + r)
    out.F = -eY * (0.5 * kPi * struve_h0(X) + y0_regular(X) + std::log(Y + r) + sumJ);
    // F_X = −e^{−Y}[1 − (π/2)H₁ − (π/2)Y₁] − e^{−Y}[D₀ + Σ D], (π/2)Y₁ = y1_regular − 1/X,
    // D₀ + 1/X = X / (r (Y + r))
    out.F_X =
        -eY * (1.0 - 0.5 * kPi * struve_h1(X) - y1_regular(X)) - eY * (X / (r * (Y + r)) + sumD);
    if (!std::isfinite(out.F) || !std::isfinite(out.F_X)) {
      // large Y (≳ 65: Y^n and n! overflow before the series converges; deep sources under
      // short waves, or the finite-depth remainder's deep part, hydro/green_function_depth.h):
      // the integrals scaled by e^{−Y}, ∫₀^Y e^{t−Y} (…) dt, by Gauss–Legendre on [Y − 40, Y] in
      // two halves (below, e^{t−Y} < e^{−40} of the rest)
      double I0 = 0.0, I1 = 0.0;
      const auto& q = legendre();
      const double a = std::max(0.0, Y - 40.0), hw = 0.25 * (Y - a);
      for (int half = 0; half < 2; ++half) {
        const double c = a + (2 * half + 1) * hw;
        for (int i = 0; i < 32; ++i) {
          const double t = c + hw * q.x[i];
          const double wt = hw * q.w[i] * std::exp(t - Y);
          const double sq = 1.0 / std::sqrt(X * X + t * t);
          I0 += wt * sq;
          I1 += wt * X * sq * sq * sq;
        }
      }
      out.F = -eY * 0.5 * kPi * (struve_h0(X) + bessel_y0(X)) - I0;
      out.F_X = -eY * (1.0 - 0.5 * kPi * (struve_h1(X) + bessel_y1(X))) + I1;
    }
  } else {
    // X > Y: Gauss–Legendre on [0, Y] of e^{t}/√(X²+t²) and e^{t} X/(X²+t²)^{3/2}
    double I0 = 0.0, I1 = 0.0;
    if (Y > 0.0) {
      const auto& q = legendre();
      for (int i = 0; i < 32; ++i) {
        const double t = 0.5 * Y * (1.0 + q.x[i]);
        const double w = 0.5 * Y * q.w[i] * std::exp(t);
        const double s = 1.0 / std::sqrt(X * X + t * t);
        I0 += w * s;
        I1 += w * X * s * s * s;
      }
    }
    out.F = -eY * (0.5 * kPi * (struve_h0(X) + bessel_y0(X)) + I0);
    out.F_X = -eY * (1.0 - 0.5 * kPi * (struve_h1(X) + bessel_y1(X))) + eY * I1;
  }
  out.F_Y = -1.0 / r - out.F;
  return out;
}

WaveGreen deep_wave_green(double K, double R, double v) {
  const double X = K * R, Y = -K * v;
  const DeepPV p = deep_pv(X, std::max(Y, 0.0));
  const double e = std::exp(K * v);
  const double j0 = bessel_j0(X), j1 = bessel_j1(X);
  WaveGreen g;
  g.G = std::complex<double>(2.0 * K * p.F, -2.0 * kPi * K * e * j0);
  g.dG_dR = 2.0 * K * K * std::complex<double>(p.F_X, kPi * e * j1);
  g.dG_dz = K * g.G + 2.0 * K / std::hypot(R, v);
  return g;
}

}  // namespace seaway::hydro
