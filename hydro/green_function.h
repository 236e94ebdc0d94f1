#pragma once
// The three-dimensional deep-water free-surface Green function of a pulsating source and its
// gradient (Wehausen & Laitone 1960, eq. 13.17; Newman 1985, "Algorithms for the free-surface
// Green function", J. Eng. Math. 19:57–67, eqs. 2–5).
//
// Frame: z up, fluid z < 0, calm free surface z = 0. Time dependence e^{iωt} (the database
// convention, hydro/database.h), K = ω²/g. For a source at ξ = (ξ, η, ζ), ζ ≤ 0, and a field
// point x = (x, y, z), z ≤ 0, R the horizontal distance and v = z + ζ ≤ 0:
//
//   G(x; ξ) = 1/r + 1/r₁ + 2K F(X, Y) − 2πiK e^{Kv} J₀(KR),
//   r = |x − ξ|,  r₁ = |x − ξ̄| (ξ̄ = (ξ, η, −ζ) the image),  X = KR,  Y = −Kv ≥ 0,
//   F(X, Y) = PV∫₀^∞ e^{−Yt} J₀(Xt) / (t − 1) dt.
//
// G satisfies K G − ∂G/∂z = 0 on z = 0 and radiates: far away G → −2πiK e^{Kv} H₀⁽²⁾(KR),
// outgoing with e^{iωt}. The Rankine parts 1/r and 1/r₁ are integrated over panels analytically
// (hydro/panel_method.cpp); this file gives the wave part 2K F − 2πiK e^{Kv} J₀ and its gradient.
//
// F in closed form (Newman 1985, eq. 5; it satisfies F_Y = −1/√(X²+Y²) − F and, at Y = 0, the
// known PV∫₀^∞ J₀(Xt)/(t−1) dt = −(π/2)[H₀(X) + Y₀(X)]):
//
//   F   = −(π/2) e^{−Y} [H₀(X) + Y₀(X)] − e^{−Y} ∫₀^Y e^{t} (X² + t²)^{−1/2} dt,
//   F_X = −e^{−Y} [1 − (π/2)(H₁(X) + Y₁(X))] + e^{−Y} ∫₀^Y e^{t} X (X² + t²)^{−3/2} dt,
//
// H_n the Struve and Y_n the Bessel functions of the second kind. The finite integral is a
// series of positive terms, Σ Jₙ/n! with Jₙ = ∫₀^Y tⁿ (X²+t²)^{−1/2} dt by the reduction
// n Jₙ = Y^{n−1} r₁ − (n−1) X² J_{n−2} (stable for X ≤ Y), and Gauss–Legendre quadrature for
// X > Y; the logarithm of J₀ = asinh(Y/X) is combined with that of Y₀ analytically so F is
// accurate down to X = 0, where F = −e^{−Y} Ei(Y). H₀, H₁: power series for X ≤ 12, and
// H_n − Y_n = (2 (X/2)ⁿ / (√π Γ(n+½))) ∫₀^∞ e^{−Xt} (1+t²)^{n−1/2} dt by Gauss–Laguerre above;
// the evaluations use Chebyshev tables fitted once to those (to X = 60, the asymptotic series
// above) and Gauss rules on [0, Y] of 8–32 points chosen by their error bound: within 1.1e-11
// of the formulas themselves (deep_pv_reference), at half the cost (docs/benchmarks.md).
// For large Y (≳ 65, where Yⁿ and n! overflow before the series converges) the finite integral
// is taken scaled by e^{−Y}, by Gauss–Legendre on [Y − 40, Y].
// Accuracy: ≤ 1e-9 relative to |F − iπ e^{−Y} J₀| over 0 ≤ X ≤ 100, 0 ≤ Y ≤ 20, measured
// against direct quadrature of the defining integrals (tests/hydro/green_function_test.cpp).
// Depth: infinite here; finite depth (John's series and this function plus a remainder) is
// hydro/green_function_depth.h.
#include <complex>

namespace seaway::hydro {

/// F(X, Y) above and its derivatives F_X, F_Y = −1/√(X²+Y²) − F. X ≥ 0, Y ≥ 0, not both 0.
struct DeepPV {
  double F = 0.0, F_X = 0.0, F_Y = 0.0;
};
DeepPV deep_pv(double X, double Y);
/// The same by the formulas as first written (Struve functions by their series and integrals,
/// 32 Gauss points on [0, Y]): deep_pv's fast path is checked against it (tests). About 3×
/// slower.
DeepPV deep_pv_reference(double X, double Y);

/// The wave part of G and its derivatives in R and z (the source at depth ζ fixed), for
/// K > 0, R ≥ 0, v = z + ζ ≤ 0 (not R = v = 0):
///   Gw = 2K F − 2πiK e^{Kv} J₀(KR),  ∂Gw/∂R = 2K² (F_X + iπ e^{Kv} J₁(KR)),
///   ∂Gw/∂z = K Gw + 2K / r₁ (from F_Y; r₁ = √(R² + v²)).
struct WaveGreen {
  std::complex<double> G, dG_dR, dG_dz;
};
WaveGreen deep_wave_green(double K, double R, double v);

/// Struve functions H₀, H₁: Chebyshev tables fitted once to the series below x = 12 and to the
/// integral forms to x = 60, the asymptotic series above (green_function.cpp); the _reference
/// versions evaluate the series and integrals themselves (exposed for tests).
double struve_h0(double x);
double struve_h1(double x);
double struve_h0_reference(double x);
double struve_h1_reference(double x);

}  // namespace seaway::hydro
