// ctest-labels: unit physics
// The deep-water free-surface Green function (hydro/green_function.h) against direct quadrature
// of its defining integrals, computed here independently of the closed form:
//   F   = PV∫₀^∞ e^{−Yt} J₀(Xt) / (t − 1) dt,
//   F_X = −PV∫₀^∞ t e^{−Yt} J₁(Xt) / (t − 1) dt,
// the pole removed by subtraction on [0, 2] (f(t) − f(1))/(t − 1) (the PV of f(1)/(t − 1) over
// [0, 2] is 0), the tail on [2, ∞) summed over half-periods of the Bessel function and, where it
// decays slowly (Y small), accelerated by repeated averaging of the partial sums (Euler's
// transform for an alternating series). And against the free-surface and radiation conditions.
#include "hydro/green_function.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

namespace {

using namespace seaway::hydro;
constexpr double kPi = std::numbers::pi;

// 20-point Gauss–Legendre on [−1, 1] (Abramowitz & Stegun table 25.4)
const double gx[10] = {0.0765265211334973, 0.2277858511416451, 0.3737060887154195,
                       0.5108670019508271, 0.6360536807265150, 0.7463319064601508,
                       0.8391169718222188, 0.9122344282513259, 0.9639719272779138,
                       0.9931285991850949};
const double gw[10] = {0.1527533871307258, 0.1491729864726037, 0.1420961093183820,
                       0.1316886384491766, 0.1181945319615184, 0.1019301198172404,
                       0.0832767415767048, 0.0626720483341091, 0.0406014298003869,
                       0.0176140071391521};

template <class F>
double gauss(const F& f, double a, double b) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double s = 0.0;
  for (int i = 0; i < 10; ++i) s += gw[i] * (f(c - h * gx[i]) + f(c + h * gx[i]));
  return s * h;
}

// PV∫₀^∞ f(t)/(t−1) dt for f with oscillation wavenumber X and decay e^{−Yt}
template <class F>
double pv_quadrature(const F& f, double X, double Y) {
  const double f1 = f(1.0);
  auto g = [&](double t) { return (f(t) - f1) / (t - 1.0); };
  const int m = 8 + int(4.0 * X);  // pieces on each of [0, 1] and [1, 2]
  double s = 0.0;
  for (int i = 0; i < m; ++i) {
    s += gauss(g, double(i) / m, double(i + 1) / m);
    s += gauss(g, 1.0 + double(i) / m, 1.0 + double(i + 1) / m);
  }
  // tail: without oscillation (X = 0) geometric pieces [t, 1.5 t] until e^{−Yt} has decayed;
  // with it, half periods π/X, each cut in sub-pieces short against the decay length 1/Y and
  // against t (the 1/(t − 1) factor)
  auto h = [&](double t) { return f(t) / (t - 1.0); };
  double t = 2.0, tail = 0.0;
  if (X == 0.0) {
    while (std::exp(-Y * t) > 1e-20) {
      tail += gauss(h, t, 1.5 * t);
      t *= 1.5;
    }
    return s + tail;
  }
  const double len = kPi / X;
  std::vector<double> partial;
  for (int k = 0; k < 3000; ++k) {
    const double end = t + len;
    while (t < end) {
      double step = std::min({len / 4.0, std::max(0.5, 0.25 * t), Y > 0 ? 2.0 / Y : 1e300});
      step = std::min(step, end - t);
      tail += gauss(h, t, t + step);
      t += step;
    }
    t = end;
    partial.push_back(tail);
    if (std::exp(-Y * t) * std::max(1.0, t) < 1e-20) return s + tail;
  }
  // not decayed: repeated averaging of the last partial sums
  std::vector<double> p(partial.end() - 40, partial.end());
  while (p.size() > 1) {
    for (std::size_t i = 0; i + 1 < p.size(); ++i) p[i] = 0.5 * (p[i] + p[i + 1]);
    p.pop_back();
  }
  return s + p[0];
}

double F_ref(double X, double Y) {
  return pv_quadrature([&](double t) { return std::exp(-Y * t) * std::cyl_bessel_j(0.0, X * t); },
                       X, Y);
}
double FX_ref(double X, double Y) {
  return pv_quadrature(
      [&](double t) { return -t * std::exp(-Y * t) * std::cyl_bessel_j(1.0, X * t); }, X, Y);
}

TEST(GreenFunction, PrincipalValueMatchesQuadrature) {
  // the range the panel method uses (X = KR, Y = −K(z+ζ)) and beyond, both sides of every
  // branch switch (X = Y, X = 12)
  const std::vector<double> Xs{0.0, 1e-3, 0.05, 0.3,  1.0,  2.5,  5.0,
                               9.0, 11.9, 12.1, 20.0, 45.0, 100.0};
  const std::vector<double> Ys{0.0, 1e-3, 0.05, 0.3, 1.0, 2.5, 5.0, 9.0, 12.5, 20.0};
  double worst = 0.0, worst_x = 0.0;
  for (double X : Xs)
    for (double Y : Ys) {
      if (X == 0.0 && Y == 0.0) continue;
      const DeepPV p = deep_pv(X, Y);
      const double ref = F_ref(X, Y);
      // relative to the modulus of the complex wave term F − iπ e^{−Y} J₀ (F itself has zeros)
      const double scale = std::hypot(ref, kPi * std::exp(-Y) * std::cyl_bessel_j(0.0, X));
      const double e = std::abs(p.F - ref) / scale;
      EXPECT_LT(e, 1e-6) << "F X " << X << " Y " << Y << " got " << p.F << " ref " << ref;
      worst = std::max(worst, e);
      if (X > 0.0 && !(Y == 0.0 && X < 0.01)) {  // F_X ~ −1/X at Y = 0: compare at X ≥ 0.05
        const double rx = FX_ref(X, Y);
        const double sx = std::hypot(rx, kPi * std::exp(-Y) * std::cyl_bessel_j(1.0, X)) +
                          std::abs(1.0 / std::hypot(X, Y)) * 1e-3;
        const double ex = std::abs(p.F_X - rx) / sx;
        EXPECT_LT(ex, 1e-6) << "F_X X " << X << " Y " << Y << " got " << p.F_X << " ref " << rx;
        worst_x = std::max(worst_x, ex);
      }
    }
  std::printf("green function: worst relative error F %.2e, F_X %.2e\n", worst, worst_x);
}

TEST(GreenFunction, FastPathIsTheReferenceFormulas) {
  // deep_pv's tables (Struve functions) and shorter Gauss rules against the formulas as first
  // written, on a dense grid over the panel method's range, both sides of each switch (X = Y,
  // X = 3Y, Y = 2, 10, 20, X = 12, 60): relative to the complex wave term as above
  double worst = 0.0, worst_h = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const double x = 0.5 * i;  // 0 … 200
    worst_h = std::max({worst_h, std::abs(struve_h0(x) - struve_h0_reference(x)),
                        std::abs(struve_h1(x) - struve_h1_reference(x))});
  }
  for (double X = 0.0; X <= 120.0; X += (X < 2.0 ? 0.0371 : X < 20.0 ? 0.173 : 0.917))
    for (double Y = 0.0; Y <= 30.0; Y += (Y < 2.5 ? 0.0419 : 0.331)) {
      if (X == 0.0 && Y == 0.0) continue;
      const DeepPV a = deep_pv(X, Y), b = deep_pv_reference(X, Y);
      const double scale = std::hypot(b.F, kPi * std::exp(-Y) * std::cyl_bessel_j(0.0, X));
      const double sx = std::hypot(b.F_X, kPi * std::exp(-Y) * std::cyl_bessel_j(1.0, X));
      worst = std::max({worst, std::abs(a.F - b.F) / scale, std::abs(a.F_X - b.F_X) / sx});
    }
  std::printf("fast path against the reference: F, F_X %.2e (relative), H0, H1 %.2e\n", worst,
              worst_h);
  EXPECT_LT(worst_h, 1e-12);
  EXPECT_LT(worst, 1e-10);
}

TEST(GreenFunction, ZeroRadiusIsExponentialIntegral) {
  // F(0, Y) = −e^{−Y} Ei(Y) (independent special function)
  for (double Y : {0.01, 0.5, 3.0, 15.0})
    EXPECT_NEAR(deep_pv(0.0, Y).F, -std::exp(-Y) * std::expint(Y), 1e-13);
  // and the X → 0 limit of the series branch joins it
  EXPECT_NEAR(deep_pv(1e-9, 2.0).F, -std::exp(-2.0) * std::expint(2.0), 1e-9);
}

TEST(GreenFunction, StruveFunctionsContinuousAcrossSeriesSwitch) {
  // H₀, H₁ by series below 12 and by the Laguerre integral above, against values of an
  // independent implementation (mpmath 1.2 struveh, 15 digits) and joining at the switch
  EXPECT_NEAR(struve_h0(1.0), 0.568656627048288, 1e-13);
  EXPECT_NEAR(struve_h1(1.0), 0.198457336201944, 1e-13);
  EXPECT_NEAR(struve_h0(12.0), -0.172534135119989, 1e-9);
  EXPECT_NEAR(struve_h1(12.0), 0.583857324642444, 1e-9);
  EXPECT_NEAR(struve_h0(30.0), -0.0960984215541621, 1e-10);
  EXPECT_NEAR(struve_h1(30.0), 0.72175037834699, 1e-10);
  EXPECT_NEAR(struve_h0(12.0 - 1e-9), struve_h0(12.0 + 1e-9), 1e-9);
  EXPECT_NEAR(struve_h1(12.0 - 1e-9), struve_h1(12.0 + 1e-9), 1e-9);
}

TEST(GreenFunction, FreeSurfaceAndRadiationConditions) {
  // K G − ∂G/∂z = 0 on z = 0 for the whole G = 1/r + 1/r₁ + Gw (source at depth ζ): the
  // Rankine parts' z-derivatives cancel on z = 0 and their sum is 2/r₁ there
  const double K = 0.7, zeta = -1.3;
  for (double R : {0.2, 1.0, 4.0, 15.0}) {
    const WaveGreen w = deep_wave_green(K, R, 0.0 + zeta);
    const double r1 = std::hypot(R, zeta);
    const std::complex<double> G = 2.0 / r1 + w.G;
    const std::complex<double> Gz = w.dG_dz;  // ∂(1/r + 1/r₁)/∂z = 0 at z = 0
    EXPECT_LT(std::abs(K * G - Gz), 1e-12 * std::abs(K * G));
  }
  // far field: Gw → −2πiK e^{Kv} H₀⁽²⁾(KR), H₀⁽²⁾ = J₀ − iY₀ (outgoing with e^{iωt})
  const double R = 400.0, v = -2.0;
  const WaveGreen w = deep_wave_green(K, R, v);
  const std::complex<double> h2(std::cyl_bessel_j(0.0, K * R), -std::cyl_neumann(0.0, K * R));
  const std::complex<double> far = std::complex<double>(0.0, -2.0 * kPi * K * std::exp(K * v)) * h2;
  // the Rankine-like 1/R parts of 2K F cancel those of 1/r + 1/r₁ = 2/r₁ far away
  EXPECT_LT(std::abs(w.G + 2.0 / std::hypot(R, v) - far), 1e-3 * std::abs(far));
  // ∂/∂R by central differences of G
  const double h = 1e-5;
  for (double Rr : {0.5, 3.0, 13.0}) {
    const auto d = (deep_wave_green(K, Rr + h, v).G - deep_wave_green(K, Rr - h, v).G) / (2 * h);
    EXPECT_LT(std::abs(deep_wave_green(K, Rr, v).dG_dR - d), 1e-7 * std::abs(d) + 1e-9);
  }
}

}  // namespace
