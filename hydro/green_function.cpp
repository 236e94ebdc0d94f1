// The deep-water free-surface Green function (hydro/green_function.h): formulas and sources there.
#include "hydro/green_function.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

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
template <int N>
const Rule<N>& legendre() {
  static const Rule<N> r = make_legendre<N>();
  return r;
}

// A Chebyshev approximant of f on [a, b]: `pieces` equal pieces, each the interpolant of
// degree n − 1 at the n Chebyshev points of the first kind (Trefethen 2013, "Approximation
// Theory and Approximation Practice", ch. 3–4), evaluated by Clenshaw's recurrence. Fitted once
// from the exact functions below; tests/hydro/green_function_test.cpp measures it against them.
class ChebTable {
 public:
  template <class Fn>
  ChebTable(Fn f, double a, double b, int pieces, int n)
      : a_(a), inv_h_(pieces / (b - a)), pieces_(pieces), n_(n), c_(std::size_t(pieces * n)) {
    const double h = (b - a) / pieces;
    std::vector<double> fk(static_cast<std::size_t>(n));
    for (int p = 0; p < pieces; ++p) {
      const double lo = a + p * h;
      for (int k = 0; k < n; ++k)
        fk[std::size_t(k)] = f(lo + 0.5 * h * (1.0 + std::cos(kPi * (k + 0.5) / n)));
      for (int j = 0; j < n; ++j) {
        double cj = 0.0;
        for (int k = 0; k < n; ++k) cj += fk[std::size_t(k)] * std::cos(kPi * j * (k + 0.5) / n);
        c_[std::size_t(p * n + j)] = (j == 0 ? 1.0 : 2.0) * cj / n;
      }
    }
  }
  double operator()(double x) const {
    const double s = (x - a_) * inv_h_;
    const int p = std::clamp(int(s), 0, pieces_ - 1);
    const double t = 2.0 * (s - p) - 1.0, t2 = 2.0 * t;
    const double* c = &c_[std::size_t(p * n_)];
    double b1 = 0.0, b2 = 0.0;
    for (int j = n_ - 1; j >= 1; --j) {
      const double b0 = c[j] + t2 * b1 - b2;
      b2 = b1;
      b1 = b0;
    }
    return c[0] + t * b1 - b2;
  }

 private:
  double a_, inv_h_;
  int pieces_, n_;
  std::vector<double> c_;
};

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
double struve_h0_reference(double x) {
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
double struve_h1_reference(double x) {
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

namespace {

// Above x = 12 the Struve functions are H₀ = Y₀ + (2/π) S₀(x)/x and H₁ = Y₁ + (2/π) S₁(x) with
// S₀ = ∫₀^∞ e^{−s} (1 + s²/x²)^{−1/2} ds and S₁ = ∫₀^∞ e^{−s} (1 + s²/x²)^{1/2} ds (the
// integrals above). Above x = 60 their asymptotic series, from the binomial series of the
// root and ∫ e^{−s} s^{2k} ds = (2k)!: S₀ = Σ_k C(−1/2, k) (2k)! x^{−2k}, S₁ = Σ_k C(1/2, k)
// (2k)! x^{−2k} (A&S 12.1.31), whose terms at x = 60 fall below 1e-19 by k = 12.
constexpr double kTableMax = 60.0;
double struve_s0(double x) { return (0.5 * kPi) * x * (struve_h0_reference(x) - bessel_y0(x)); }
double struve_s1(double x) { return (0.5 * kPi) * (struve_h1_reference(x) - bessel_y1(x)); }
double asymptotic_s(double x, double nu) {
  // Σ_k C(ν, k) (2k)! x^{−2k}, k = 0..11 (ν = ∓1/2)
  const double e = 1.0 / (x * x);
  double term = 1.0, sum = 1.0;
  for (int k = 1; k < 12; ++k) {
    term *= (nu - (k - 1)) / k * (2.0 * k) * (2.0 * k - 1.0) * e;
    sum += term;
  }
  return sum;
}
// The tables: H₀, H₁ on [0, 12] (24 pieces of degree 10, entire functions); S₀, S₁ in
// u = 12/x on [0.2, 1] (x 12–60; 4 pieces of degree 15).
struct StruveTables {
  ChebTable h0{[](double x) { return struve_h0_reference(x); }, 0.0, kSeriesMax, 24, 11};
  ChebTable h1{[](double x) { return struve_h1_reference(x); }, 0.0, kSeriesMax, 24, 11};
  ChebTable s0{[](double u) { return struve_s0(kSeriesMax / u); }, kSeriesMax / kTableMax, 1.0, 4,
               16};
  ChebTable s1{[](double u) { return struve_s1(kSeriesMax / u); }, kSeriesMax / kTableMax, 1.0, 4,
               16};
};
const StruveTables& struve_tables() {
  static const StruveTables t;
  return t;
}

// H₀ − Y₀ and H₁ − Y₁ for x > 12 (so that Y₀, Y₁ are evaluated once where both are needed)
double h0_minus_y0_large(double x) {
  const double s = x <= kTableMax ? struve_tables().s0(kSeriesMax / x) : asymptotic_s(x, -0.5);
  return (2.0 / kPi) * s / x;
}
double h1_minus_y1_large(double x) {
  const double s = x <= kTableMax ? struve_tables().s1(kSeriesMax / x) : asymptotic_s(x, 0.5);
  return (2.0 / kPi) * s;
}

}  // namespace

double struve_h0(double x) {
  if (x <= kSeriesMax) return struve_tables().h0(x);
  return bessel_y0(x) + h0_minus_y0_large(x);
}

double struve_h1(double x) {
  if (x <= kSeriesMax) return struve_tables().h1(x);
  return bessel_y1(x) + h1_minus_y1_large(x);
}

namespace {

// F and F_X (formulas in the header); kReference: the Struve functions by their series and
// integrals and 32 Gauss points on [0, Y], as first written — the fast path's reference.
// eY = e^{−Y}, which the caller also needs.
template <bool kReference>
DeepPV deep_pv_impl(double X, double Y, double eY) {
  SEAWAY_CHECK(X >= 0.0 && Y >= 0.0 && (X > 0.0 || Y > 0.0),
               "deep_pv: needs X, Y >= 0, not both 0");
  const auto h0 = [](double x) { return kReference ? struve_h0_reference(x) : struve_h0(x); };
  const auto h1 = [](double x) { return kReference ? struve_h1_reference(x) : struve_h1(x); };
  DeepPV out;
  const double r = std::sqrt(X * X + Y * Y);  // (not hypot: X, Y are far from overflow)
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
    out.F = -eY * (0.5 * kPi * h0(X) + y0_regular(X) + std::log(Y + r) + sumJ);
    // F_X = −e^{−Y}[1 − (π/2)H₁ − (π/2)Y₁] − e^{−Y}[D₀ + Σ D], (π/2)Y₁ = y1_regular − 1/X,
    // D₀ + 1/X = X / (r (Y + r))
    out.F_X = -eY * (1.0 - 0.5 * kPi * h1(X) - y1_regular(X)) - eY * (X / (r * (Y + r)) + sumD);
    if (!std::isfinite(out.F) || !std::isfinite(out.F_X)) {
      // large Y (≳ 65: Y^n and n! overflow before the series converges; deep sources under
      // short waves, or the finite-depth remainder's deep part, hydro/green_function_depth.h):
      // the integrals scaled by e^{−Y}, ∫₀^Y e^{t−Y} (…) dt, by Gauss–Legendre on [Y − 40, Y] in
      // two halves (below, e^{t−Y} < e^{−40} of the rest)
      double I0 = 0.0, I1 = 0.0;
      const auto& q = legendre<32>();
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
      out.F = -eY * 0.5 * kPi * (h0(X) + bessel_y0(X)) - I0;
      out.F_X = -eY * (1.0 - 0.5 * kPi * (h1(X) + bessel_y1(X))) + I1;
    }
  } else {
    // X > Y: Gauss–Legendre on [0, Y] of e^{t}/√(X²+t²) and e^{t} X/(X²+t²)^{3/2}. The
    // integrands' nearest singularities are at t = ±iX, so on [0, Y] with Y < X an n-point rule
    // errs by about ρ^{−2n}, ρ ≥ 4.6 the Bernstein ellipse through them (≥ 12 for X ≥ 3Y),
    // and e^t by (Y/4)^{2n}/(2n)!: 8 points for Y ≤ 2, X ≥ 3Y, 12 for Y ≤ 10, 20 for Y ≤ 20,
    // else 32 — each below 1e-15 of the integral (measured against 32 in the tests).
    double I0 = 0.0, I1 = 0.0;
    const auto gauss = [&](const auto& q) {
      for (std::size_t i = 0; i < q.x.size(); ++i) {
        const double t = 0.5 * Y * (1.0 + q.x[i]);
        const double w = 0.5 * Y * q.w[i] * std::exp(t);
        const double s = 1.0 / std::sqrt(X * X + t * t);
        I0 += w * s;
        I1 += w * X * s * s * s;
      }
    };
    if (Y > 0.0) {
      if (kReference || Y > 20.0)
        gauss(legendre<32>());
      else if (Y <= 2.0 && X >= 3.0 * Y)
        gauss(legendre<8>());
      else if (Y <= 10.0)
        gauss(legendre<12>());
      else
        gauss(legendre<20>());
    }
    // H₀ + Y₀ and H₁ + Y₁; above 12 as (H − Y) + 2Y, each Bessel function evaluated once
    const double y0 = bessel_y0(X), y1 = bessel_y1(X);
    const bool large = !kReference && X > kSeriesMax;
    const double p0 = large ? h0_minus_y0_large(X) + 2.0 * y0 : h0(X) + y0;
    const double p1 = large ? h1_minus_y1_large(X) + 2.0 * y1 : h1(X) + y1;
    out.F = -eY * (0.5 * kPi * p0 + I0);
    out.F_X = -eY * (1.0 - 0.5 * kPi * p1) + eY * I1;
  }
  out.F_Y = -1.0 / r - out.F;
  return out;
}

}  // namespace

DeepPV deep_pv(double X, double Y) { return deep_pv_impl<false>(X, Y, std::exp(-Y)); }
DeepPV deep_pv_reference(double X, double Y) { return deep_pv_impl<true>(X, Y, std::exp(-Y)); }

WaveGreen deep_wave_green(double K, double R, double v) {
  const double X = K * R, Y = std::max(-K * v, 0.0);
  const double e = std::exp(-Y);  // e^{Kv}
  const DeepPV p = deep_pv_impl<false>(X, Y, e);
  const double j0 = bessel_j0(X), j1 = bessel_j1(X);
  WaveGreen g;
  g.G = std::complex<double>(2.0 * K * p.F, -2.0 * kPi * K * e * j0);
  g.dG_dR = 2.0 * K * K * std::complex<double>(p.F_X, kPi * e * j1);
  g.dG_dz = K * g.G + 2.0 * K / std::sqrt(R * R + v * v);
  return g;
}

}  // namespace seaway::hydro
