// ctest-labels: unit physics
// The finite-depth free-surface Green function (hydro/green_function_depth.h) against a direct
// quadrature of its defining integral (John 1950; Wehausen & Laitone 1960 eq. 13.18), written
// here independently of the class's series and remainder:
//   Gw = G − 1/r − 1/r₁ − 1/r₂ = PV∫₀^∞ [2f(k) − e^{k(z+ζ)}] J₀(kR) dk − 2πi C₀ J₀(k₀R),
//   2f = (k+K)(e^{kz} + e^{−k(z+2h)})(e^{kζ} + e^{−k(ζ+2h)}) / (k(1 − e^{−2kh}) − K(1 + e^{−2kh}))
// (the product form of 2(k+K) e^{−kh} cosh k(z+h) cosh k(ζ+h) / (k sinh kh − K cosh kh)),
// using ∫₀^∞ e^{kv} J₀(kR) dk = 1/r₁ (Lipschitz); the pole at k₀ by folding [0, 2k₀] about it
// (∫₀^{k₀} [F(k₀+t) + F(k₀−t)] dt, where the simple pole cancels), the tail on [2k₀, ∞) by
// Gauss–Legendre on panels short against h, 1/R, 1/|z+ζ| and k, up to e^{k(z+ζ)} < e^{−55}.
// The gradient likewise with ∂/∂R J₀(kR) = −k J₁(kR) and the z, ζ derivatives of 2f.
// K = ∞: G∞ − 1/r + 1/r₁ − 1/r₂ = ∫₀^∞ [e^{kv} − (e^{kz} + e^{−k(z+2h)})(e^{kζ} + e^{−k(ζ+2h)})
// / (1 + e^{−2kh})] J₀(kR) dk (no pole).
#include "hydro/green_function_depth.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include "hydro/green_function.h"

namespace {

using namespace seaway::hydro;
using cd = std::complex<double>;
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

using Vec4 = std::array<double, 4>;  // G, ∂R, ∂z, ∂ζ

template <class F>
void gauss(const F& f, double a, double b, Vec4& acc) {
  const double c = 0.5 * (a + b), hw = 0.5 * (b - a);
  for (int i = 0; i < 10; ++i)
    for (double t : {c - hw * gx[i], c + hw * gx[i]}) {
      const Vec4 v = f(t);
      for (int m = 0; m < 4; ++m) acc[m] += hw * gw[i] * v[m];
    }
}

// k₀ tanh k₀h = K by bisection (independent of ocean::wavenumber)
double k0_bisect(double K, double h) {
  double lo = 0.0, hi = K + 1.0 / h + 10.0;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    (m * std::tanh(m * h) < K ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

struct Reference {
  cd G, dR, dz, ds;
};

// the defining integral at (K, h), K = ∞ for the infinite-frequency limit
Reference reference(double K, double h, double R, double z, double s) {
  const bool inf = std::isinf(K);
  const double v = z + s;
  // integrand vector: [2f − e^{kv}] times J₀, −k J₁, and the z, ζ derivatives times J₀
  auto F = [&](double k) -> Vec4 {
    const double b = std::exp(-2.0 * k * h);
    const double az = std::exp(k * z), bz = std::exp(-k * (z + 2.0 * h));
    const double as = std::exp(k * s), bs = std::exp(-k * (s + 2.0 * h));
    const double c = (k + K) / (k * (1.0 - b) - K * (1.0 + b));
    const double f = c * (az + bz) * (as + bs) - std::exp(k * v);
    const double fz = c * k * (az - bz) * (as + bs) - k * std::exp(k * v);
    const double fs = c * k * (az + bz) * (as - bs) - k * std::exp(k * v);
    const double j0 = std::cyl_bessel_j(0.0, k * R), j1 = std::cyl_bessel_j(1.0, k * R);
    return {f * j0, -f * k * j1, fz * j0, fs * j0};
  };
  // K = ∞: e^{kv} − E/(1+b), E the product above
  auto Finf = [&](double k) -> Vec4 {
    const double b = std::exp(-2.0 * k * h);
    const double az = std::exp(k * z), bz = std::exp(-k * (z + 2.0 * h));
    const double as = std::exp(k * s), bs = std::exp(-k * (s + 2.0 * h));
    const double e = std::exp(k * v);
    const double f = e - (az + bz) * (as + bs) / (1.0 + b);
    const double fz = k * e - k * (az - bz) * (as + bs) / (1.0 + b);
    const double fs = k * e - k * (az + bz) * (as - bs) / (1.0 + b);
    const double j0 = std::cyl_bessel_j(0.0, k * R), j1 = std::cyl_bessel_j(1.0, k * R);
    return {f * j0, -f * k * j1, fz * j0, fs * j0};
  };
  Vec4 acc{0, 0, 0, 0};
  double start = 0.0;
  const double k0 = inf ? 0.0 : k0_bisect(K, h);
  if (!inf) {
    // fold [0, 2k₀] about the pole: ∫₀^{k₀} [F(k₀+t) + F(k₀−t)] dt, on panels
    auto folded = [&](double t) -> Vec4 {
      const Vec4 a = F(k0 + t), b = F(k0 - t);
      return {a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]};
    };
    const int m = 8 + int(3.0 * k0 * std::max(R, h));
    for (int i = 0; i < m; ++i) gauss(folded, k0 * i / m, k0 * (i + 1) / m, acc);
    start = 2.0 * k0;
  }
  const double kmax = std::max(start, 0.0) + 55.0 / std::min(std::abs(v), h);
  double k = start;
  while (k < kmax) {
    double w = std::max(0.5 / h, 0.25 * k);
    if (R > 0.0) w = std::min(w, 2.0 / R);
    w = std::min(w, 2.0 / std::max(std::abs(v), 1e-300));
    w = std::min(w, kmax - k);
    if (inf)
      gauss(Finf, k, k + w, acc);
    else
      gauss(F, k, k + w, acc);
    k += w;
  }
  Reference r;
  r.G = acc[0];
  r.dR = acc[1];
  r.dz = acc[2];
  r.ds = acc[3];
  if (!inf) {
    // −2πi C₀ J₀(k₀R), C₀ = (k₀² − K²) cosh k₀(z+h) cosh k₀(ζ+h) / (K + h(k₀² − K²)), with
    // k₀² − K² = k₀² (1 − tanh² k₀h) (K = k₀ tanh k₀h; the difference would lose 9 digits at
    // Kh = 4π)
    const double d = k0 * k0 / (std::cosh(k0 * h) * std::cosh(k0 * h));
    const double chz = std::cosh(k0 * (z + h)), chs = std::cosh(k0 * (s + h));
    const double C0 = d * chz * chs / (K + h * d);
    const double j0 = std::cyl_bessel_j(0.0, k0 * R), j1 = std::cyl_bessel_j(1.0, k0 * R);
    r.G += cd(0.0, -2.0 * kPi * C0 * j0);
    r.dR += cd(0.0, 2.0 * kPi * C0 * k0 * j1);
    r.dz += cd(0.0, -2.0 * kPi * C0 * j0 * k0 * std::tanh(k0 * (z + h)));
    r.ds += cd(0.0, -2.0 * kPi * C0 * j0 * k0 * std::tanh(k0 * (s + h)));
  }
  return r;
}

double rel(cd a, cd b, double scale) { return std::abs(a - b) / scale; }

// over the range the panel method uses: R/h 0–4 (both sides of the switch at h/2), z/h and
// ζ/h from the seabed to just below the surface, the given Kh; returns the worst errors
std::pair<double, double> check_against_quadrature(const std::vector<double>& khs) {
  const double h = 1.0;
  const std::vector<double> Rs{0.0, 0.02, 0.2, 0.49, 0.51, 4.0};
  const std::vector<std::pair<double, double>> zs{{-0.001, -0.001}, {-0.01, -0.2}, {-0.3, -0.3},
                                                  {-0.2, -1.0},     {-1.0, -1.0},  {-0.002, -0.99}};
  double worst = 0.0, worst_grad = 0.0;
  for (double Kh : khs) {
    const FiniteDepthGreen g(Kh / h, h);
    for (double R : Rs)
      for (auto [z, s] : zs) {
        if (R >= 0.5 && z + s > -0.02) continue;  // (the reference's tail: R ≥ h/2 oscillates)
        const Reference ref = reference(Kh / h, h, R, z, s);
        const DepthWaveGreen w = g.wave(R, z, s);
        const double sc = std::abs(ref.G);
        const double sg = std::abs(ref.dR) + std::abs(ref.dz) + std::abs(ref.ds);
        const double e = rel(w.G, ref.G, sc);
        const double eg = std::max(
            {rel(w.dG_dR, ref.dR, sg), rel(w.dG_dz, ref.dz, sg), rel(w.dG_dzeta, ref.ds, sg)});
        worst = std::max(worst, e);
        worst_grad = std::max(worst_grad, eg);
        EXPECT_LT(e, 1e-6) << "Kh " << Kh << " R " << R << " z " << z << " zeta " << s << ": "
                           << w.G << " vs " << ref.G;
        EXPECT_LT(eg, 1e-6) << "Kh " << Kh << " R " << R << " z " << z << " zeta " << s << ": dR "
                            << w.dG_dR << " vs " << ref.dR << ", dz " << w.dG_dz << " vs " << ref.dz
                            << ", dzeta " << w.dG_dzeta << " vs " << ref.ds;
      }
  }
  return {worst, worst_grad};
}

TEST(FiniteDepthGreenFunction, MatchesDirectQuadratureOfTheDefiningIntegral) {
  const auto [e, eg] = check_against_quadrature({0.05, 0.5, 2.0});
  std::printf("finite-depth G, Kh 0.05-2: worst relative error %.2e (gradient %.2e)\n", e, eg);
}

// short waves over deep water: Kh 4π (two wavelengths) and 40, where the deep-water part's
// Y = −K(z + ζ) reaches 80 (hydro/green_function.cpp's large-Y branch)
TEST(FiniteDepthGreenFunction, MatchesDirectQuadratureAtShortWaves) {
  const auto [e, eg] = check_against_quadrature({4.0 * kPi, 40.0});
  std::printf("finite-depth G, Kh 4pi and 40: worst relative error %.2e (gradient %.2e)\n", e, eg);
}

TEST(FiniteDepthGreenFunction, InfiniteFrequencyLimitMatchesQuadrature) {
  const double h = 2.0, inf = std::numeric_limits<double>::infinity();
  const FiniteDepthGreen g(inf, h);
  double worst = 0.0;
  for (double R : {0.0, 0.1, 0.6, 0.99, 1.01, 3.0, 7.0})
    for (auto [z, s] : std::vector<std::pair<double, double>>{
             {-0.002, -0.004}, {-0.1, -1.0}, {-1.0, -1.0}, {-2.0, -1.5}, {-2.0, -2.0}}) {
      if (R >= 1.0 && z + s > -0.04) continue;
      const Reference ref = reference(inf, h, R, z, s);
      const DepthWaveGreen w = g.wave(R, z, s);
      // scale: the full G∞ (the wave part alone tends to 0 far away)
      const double full = std::abs(ref.G.real() + 1.0 / std::hypot(R, z - s) -
                                   1.0 / std::hypot(R, z + s) + 1.0 / std::hypot(R, z + s + 2 * h));
      const double sc = std::max(std::abs(ref.G), full);
      const double e = rel(w.G, ref.G, sc);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-6) << "R " << R << " z " << z << " zeta " << s << ": " << w.G << " vs "
                         << ref.G;
      const double sg = std::abs(ref.dR) + std::abs(ref.dz) + std::abs(ref.ds) + 1e-3 / (h * h);
      EXPECT_LT(rel(w.dG_dR, ref.dR, sg), 1e-6) << R << " " << z << " " << s;
      EXPECT_LT(rel(w.dG_dz, ref.dz, sg), 1e-6) << R << " " << z << " " << s;
      EXPECT_LT(rel(w.dG_dzeta, ref.ds, sg), 1e-6) << R << " " << z << " " << s;
    }
  std::printf("finite-depth G at K = inf: worst relative error %.2e\n", worst);
}

// the propagating and evanescent roots satisfy their dispersion relations
TEST(FiniteDepthGreenFunction, RootsSatisfyTheDispersionRelations) {
  for (double Kh : {0.01, 0.3, 3.0, 30.0}) {
    const double h = 7.0, K = Kh / h;
    const FiniteDepthGreen g(K, h);
    EXPECT_NEAR(g.k0() * std::tanh(g.k0() * h), K, 1e-13 * K);
    for (std::size_t n = 0; n < g.evanescent().size(); ++n) {
      const double k = g.evanescent()[n];
      EXPECT_GT(k * h, (n + 0.5) * kPi);
      EXPECT_LT(k * h, (n + 1.0) * kPi);
      EXPECT_NEAR(k * std::tan(k * h), -K, 1e-9 * (K + k));
    }
  }
}

// far from the source (R = 3h, both on the surface) G + 1/r + 1/r₁ + 1/r₂ satisfies the
// free-surface condition K G − ∂G/∂z = 0 at z = 0 and ∂G/∂z = 0 on the seabed
TEST(FiniteDepthGreenFunction, SatisfiesTheBoundaryConditions) {
  const double h = 3.0, K = 0.8;
  const FiniteDepthGreen g(K, h);
  for (double R : {0.3, 1.2, 9.0}) {
    const double s = -1.1;
    // free surface, z = 0: 1/r + 1/r₁ have ∂/∂z sum 0 there, and K(1/r + 1/r₁) added
    const DepthWaveGreen top = g.wave(R, 0.0, s);
    const double r = std::hypot(R, s), r2 = std::hypot(R, s + 2 * h);
    const cd G = top.G + 2.0 / r + 1.0 / r2;
    const cd dz = top.dG_dz + 0.0 - (s + 2 * h) / (r2 * r2 * r2);
    EXPECT_LT(std::abs(K * G - dz), 1e-7 * std::abs(K * G)) << R;
    // seabed, z = −h: 1/r₂'s and 1/r's derivatives cancel; 1/r₁'s remains
    const DepthWaveGreen bot = g.wave(R, -h, s);
    const double v = -h + s, r1 = std::hypot(R, v);
    const cd dzb = bot.dG_dz - (-h - s) / std::pow(std::hypot(R, -h - s), 3) - v / (r1 * r1 * r1) -
                   (-h + s + 2 * h) / std::pow(std::hypot(R, s + h), 3);
    EXPECT_LT(std::abs(dzb), 1e-7 * std::abs(bot.G)) << R;
  }
}

// as h → ∞ at fixed K the full G tends to the deep-water function (hydro/green_function.h)
TEST(FiniteDepthGreenFunction, TendsToTheDeepWaterFunction) {
  const double K = 1.0;
  std::vector<double> worsts;
  for (double Kh : {4.0 * kPi, 8.0 * kPi}) {
    const double h = Kh / K;
    const FiniteDepthGreen g(K, h);
    double worst = 0.0;
    for (double R : {0.1, 1.0, 3.0, 6.0})
      for (double z : {-0.2, -1.0})
        for (double s : {-0.1, -1.5}) {
          const cd full = g.wave(R, z, s).G + 1.0 / std::hypot(R, z + s + 2 * h);  // G − 1/r − 1/r₁
          const cd deep = deep_wave_green(K, R, z + s).G;
          worst = std::max(worst, std::abs(full - deep) / std::abs(deep));
        }
    std::printf("Kh = %.2f: max |G_h − G_deep| / |G_deep| = %.2e\n", Kh, worst);
    worsts.push_back(worst);
  }
  // two and four wavelengths deep: the correction is a few 1e-3 of G and falls faster than
  // 1/h² (the seabed's images cancel to a dipole and higher: 1/r₂ alone would fall as 1/h)
  EXPECT_LT(worsts[0], 3e-3);
  EXPECT_LT(worsts[1], worsts[0] / 4.0);
}

// K = 0 (the zero-frequency limit, rigid lid and seabed) against the method of images, written
// here independently of the class's series and integral: with t = z + h, s = ζ + h the Neumann
// walls t = 0 and t = h reflect the source into t′ = ±s + 2mh (m ∈ ℤ), so
//   G₀ = Σ_m [1/ρ(t − s − 2mh) + 1/ρ(t + s − 2mh)] − Σ_{m≠0} 1/(h|m|) + const,  ρ(u) = √(R² + u²),
// the subtracted 1/(h|m|) making the sum converge (the ±m pairs' remainders fall as 1/m³;
// M = 20000 terms leave ≈ 1e-9 of 1/h). G₀ is defined up to that constant (the class fixes it by
// −(2/h) ln(R/h) in the uniform mode), so what is compared are differences G₀(x) − G₀(x_ref)
// across the switch between the class's two forms (R = h/2), and the gradient (∂R, ∂z, ∂ζ).
TEST(FiniteDepthGreenFunction, ZeroFrequencyLimitMatchesTheMethodOfImages) {
  const double h = 2.0;
  const FiniteDepthGreen g0(0.0, h);
  ASSERT_TRUE(g0.zero_frequency());
  struct Full {
    double G, GR, Gz, Gs;
  };
  // the class's G₀ with its Rankine parts put back
  auto cls = [&](double R, double z, double zeta) {
    const DepthWaveGreen w = g0.wave(R, z, zeta);
    const double d = z - zeta, v = z + zeta, v2 = z + zeta + 2.0 * h;
    const double r = std::hypot(R, d), r1 = std::hypot(R, v), r2 = std::hypot(R, v2);
    Full f{w.G.real() + 1 / r + 1 / r1 + 1 / r2,
           w.dG_dR.real() - R / (r * r * r) - R / (r1 * r1 * r1) - R / (r2 * r2 * r2),
           w.dG_dz.real() - d / (r * r * r) - v / (r1 * r1 * r1) - v2 / (r2 * r2 * r2),
           w.dG_dzeta.real() + d / (r * r * r) - v / (r1 * r1 * r1) - v2 / (r2 * r2 * r2)};
    EXPECT_EQ(w.G.imag(), 0.0);
    return f;
  };
  auto images = [&](double R, double z, double zeta) {
    const double t = z + h, sz = zeta + h;
    Full f{0, 0, 0, 0};
    const int M = 20000;
    for (int m = -M; m <= M; ++m) {
      for (int sign : {+1, -1}) {
        const double u = t - (sign * sz + 2.0 * m * h);  // t − t′
        const double rho = std::hypot(R, u), r3 = rho * rho * rho;
        f.G += 1.0 / rho;
        f.GR -= R / r3;
        f.Gz -= u / r3;
        f.Gs += sign * u / r3;  // ∂t′/∂s = sign
      }
      if (m != 0) f.G -= 1.0 / (h * std::abs(m));
    }
    return f;
  };
  const Full c_ref = cls(1.3 * h, -0.3 * h, -0.6 * h), i_ref = images(1.3 * h, -0.3 * h, -0.6 * h);
  double worst = 0.0, worst_grad = 0.0;
  for (double R : {0.0, 0.05 * h, 0.3 * h, 0.49 * h, 0.51 * h, 1.0 * h, 3.0 * h})
    for (auto [z, zeta] : std::vector<std::array<double, 2>>{
             {-0.1 * h, -0.2 * h}, {-0.5 * h, -0.9 * h}, {-0.95 * h, -0.05 * h}, {-0.7, -0.7}}) {
      if (R == 0.0 && z == zeta) continue;
      const Full c = cls(R, z, zeta), im = images(R, z, zeta);
      const double scale = 1.0 / h;  // the size of G₀'s smooth part
      const double dG = std::abs((c.G - c_ref.G) - (im.G - i_ref.G)) / scale;
      const double gs = 1.0 / (h * h);
      const double dg =
          std::max({std::abs(c.GR - im.GR), std::abs(c.Gz - im.Gz), std::abs(c.Gs - im.Gs)}) / gs;
      worst = std::max(worst, dG);
      worst_grad = std::max(worst_grad, dg);
      EXPECT_LT(dG, 1e-6) << "R " << R << " z " << z << " zeta " << zeta;
      EXPECT_LT(dg, 1e-6) << "R " << R << " z " << z << " zeta " << zeta;
    }
  std::printf("K = 0 against the images: worst |dG| %.2e / (1/h), gradient %.2e / (1/h^2)\n", worst,
              worst_grad);
  // and the uniform mode: far away G₀ → −(2/h) ln(R/h) (the constant the class chose; the first
  // evanescent mode, (4/h) K₀(6π), is 3e-9 of 1/h here)
  const Full far = cls(6.0 * h, -0.4 * h, -0.8 * h);
  EXPECT_NEAR(far.G, -2.0 / h * std::log(6.0), 1e-8 / h);
}

}  // namespace
