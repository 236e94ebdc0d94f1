#pragma once
// The three-dimensional finite-depth free-surface Green function of a pulsating source and its
// gradient, for water of depth h (seabed z = −h, fluid −h < z < 0, calm free surface z = 0).
//
// Time dependence e^{iωt} (as hydro/green_function.h), K = ω²/g, k₀ the real root of
// k₀ tanh(k₀h) = K (ocean::wavenumber), kₙ (n ≥ 1) the roots of kₙ tan(kₙh) = −K on
// ((n − ½)π/h, nπ/h). For a source at ξ = (ξ, η, ζ) and a field point x = (x, y, z), R the
// horizontal distance, the defining integral (John 1950, "On the motion of floating bodies II",
// Comm. Pure Appl. Math. 3:45, eq. 2.15; Wehausen & Laitone 1960, "Surface waves", eq. 13.18):
//
//   G = 1/r + 1/r₂ + 2 PV∫₀^∞ (k + K) e^{−kh} cosh k(z+h) cosh k(ζ+h) / (k sinh kh − K cosh kh)
//                       J₀(kR) dk  −  2πi C₀ J₀(k₀R),
//   C₀ = (k₀² − K²) cosh k₀(z+h) cosh k₀(ζ+h) / (K + h (k₀² − K²)),
//
// r = |x − ξ|, r₂ = √(R² + (z + ζ + 2h)²) (the image in the seabed). G satisfies KG − ∂G/∂z = 0
// on z = 0, ∂G/∂z = 0 on z = −h, and radiates (far away −2πi C₀ H₀⁽²⁾(k₀R), outgoing with
// e^{iωt}; the sign of the imaginary part is that of the deep-water function, to which G tends
// as h → ∞). G depends on z and ζ separately (symmetric in them), not only on z + ζ.
//
// Two evaluations, switched at R = h/2:
// - R ≥ h/2: John's eigenfunction series (John 1950, eq. 2.16; Newman 1985, "Algorithms for
//   the free-surface Green function", J. Eng. Math. 19:57, eq. 30),
//     G = −2π C₀ [Y₀(k₀R) + i J₀(k₀R)] + 4 Σₙ Cₙ K₀(kₙR),
//     Cₙ = (kₙ² + K²) cos kₙ(z+h) cos kₙ(ζ+h) / (h (kₙ² + K²) − K),
//   whose terms fall as e^{−kₙR} ≤ e^{−(n−½)πR/h}: 24 terms are below 1e-15 relative at R = h/2.
// - R < h/2: the integral, with the deep-water function (hydro/green_function.h, evaluated with
//   K) taken out so that what is left is smooth (the "deep-water function plus a smooth
//   remainder" of Newman 1985, §5, computed here by quadrature rather than his tabulation):
//     G = 1/r + 1/r₁ + 1/r₂ + 2K F(KR, −K(z+ζ)) + Rem − 2πi C₀ J₀(k₀R),
//     Rem = PV∫₀^∞ [(k+K) E(k) / Δ(k) − (k+K) e^{k(z+ζ)} / (k − K)] J₀(kR) dk,
//     E = e^{k(z+ζ)} + e^{−k(z+ζ+4h)} + e^{k(z−ζ−2h)} + e^{−k(z−ζ+2h)},
//     Δ = (k−K) − (k+K) e^{−2kh}.
//   The bracket falls as e^{−k(2h − |z−ζ|)} ≤ e^{−kh} and has simple poles at k₀ (residue
//   2C₀) and K (residue −2K e^{K(z+ζ)}); they are subtracted with J₀ at the pole, their principal
//   values added in closed form (PV∫₀^L dk/(k−a) = ln((L−a)/a)), and the smooth rest integrated by
//   composite 16-point Gauss–Legendre on panels of width ≤ 3/h (geometric panels near k = 0 when
//   k₀h is small: the bracket's nearest singularities are at −k₀ and ±i k₁) up to
//   L = 2 max(k₀, K) + 40/h (40/h alone when k₀h > 15). The nodes and their (k, K, h)-only factors
//   are tabulated once per (K, h) (the class below).
// - K = ∞ (A(∞): φ = 0 on z = 0, ∂φ/∂z = 0 on z = −h), the limit of both forms:
//     G∞ = 1/r − 1/r₁ + 1/r₂ + PV∫₀^∞ [e^{k(z+ζ)} − E(k) / (1 + e^{−2kh})] J₀(kR) dk  (R < h/2),
//     G∞ = (4/h) Σₙ cos μₙ(z+h) cos μₙ(ζ+h) K₀(μₙR),  μₙ = (n − ½)π/h  (R ≥ h/2).
// - K = 0 (A(0): ∂φ/∂z = 0 on z = 0 and on z = −h, the channel's static function): the series
//   G₀ = −(2/h) ln(R/h) + (4/h) Σₙ cos(nπ(z+h)/h) cos(nπ(ζ+h)/h) K₀(nπR/h) (R ≥ h/2; the
//   uniform mode's constant is a choice: G₀ is defined up to one), and for R < h/2
//   G₀ = 1/r + 1/r₁ + 1/r₂ + ∫₀^∞ [E/(1 − e^{−2kh}) − e^{k(z+ζ)} − (2/kh) e^{−kh}] J₀(kR) dk
//        − (2/h) ln((h + √(h² + R²))/h),
//   the last term the regularised integral of what was subtracted, ∫₀^∞ (e^{−ak} J₀(bk) −
//   e^{−ck})/k dk = ln(2c/(a + √(a² + b²))), its constant matched to the series' as R → ∞
//   (where the bracket's integral vanishes). A source's flux has nowhere to go but out
//   horizontally: G₀ grows like −(2/h) ln R, and only potentials of bodies whose normal
//   velocity has no net flux are independent of the constant (hydro/panel_method.h, A(0)).
// What this class returns is G minus its Rankine parts, the wave part, smooth at r → 0:
//   finite K and K = 0:  Gw = G − 1/r − 1/r₁ − 1/r₂ (real at K = 0);   K = ∞:  Gw = G∞ − 1/r +
//   1/r₁ − 1/r₂ (real)
// (the panel method integrates 1/r, 1/r₁ and 1/r₂ over its panels analytically).
// Accuracy: ≤ 1e-6 relative to |Gw| (and the gradient to |∇Gw|) against a direct quadrature of
// the defining integral written independently in tests/hydro/green_function_depth_test.cpp, over
// 0 ≤ R/h ≤ 4, −1 ≤ z/h, ζ/h ≤ 0 (z + ζ ≤ −0.002h), 0.05 ≤ Kh ≤ 40; measured numbers in
// docs/validation.md ("Finite depth").
#include <cmath>
#include <complex>
#include <vector>

namespace seaway::hydro {

/// The wave part of the finite-depth G and its derivatives in R, z (field) and ζ (source).
struct DepthWaveGreen {
  std::complex<double> G, dG_dR, dG_dz, dG_dzeta;
};

/// The vertical eigenfunction of the propagating mode, cosh k₀(z+h)/cosh k₀h, in a form stable
/// for large k₀h: (e^{k₀z} + e^{−k₀(z+2h)}) / (1 + e^{−2k₀h}).
inline double vertical_eigenfunction(double k0, double h, double z) {
  return (std::exp(k0 * z) + std::exp(-k0 * (z + 2.0 * h))) / (1.0 + std::exp(-2.0 * k0 * h));
}

/// The finite-depth wave part for one (K, h): the roots and quadrature tabulated at
/// construction (a few µs), then any number of evaluations (thread-safe, const).
class FiniteDepthGreen {
 public:
  /// K = ω²/g > 0 [1/m], +∞ (the infinite-frequency limit) or 0 (the zero-frequency limit,
  /// rigid lid), depth h > 0 [m].
  FiniteDepthGreen(double K, double depth_m);
  /// Gw at horizontal distance R ≥ 0, field depth z and source depth ζ in [−h, 0] (not
  /// R = 0 with z + ζ = 0). See the file comment for what is subtracted.
  DepthWaveGreen wave(double R, double z, double zeta) const;
  double k0() const { return k0_; }  ///< the propagating wavenumber (∞ when K = ∞) [1/m]
  double K() const { return K_; }
  double depth_m() const { return h_; }
  bool infinite_frequency() const { return inf_; }
  bool zero_frequency() const { return static_; }
  /// the evanescent roots kₙ (μₙ when K = ∞) used by the series [1/m]
  const std::vector<double>& evanescent() const { return kn_; }
  /// cosh k₀(z+h)/cosh k₀h, stable for large k₀h (1 when K = ∞ is not meaningful: 0)
  double vertical(double z) const;

 private:
  DepthWaveGreen series(double R, double z, double zeta) const;
  DepthWaveGreen integral(double R, double z, double zeta) const;
  double K_, h_, k0_ = 0.0;
  bool inf_ = false, static_ = false;
  double c0_ = 0.0;         // C₀ / (Z(z) Z(ζ)) with Z = vertical()
  std::vector<double> kn_;  // evanescent roots
  std::vector<double> cn_;  // (kₙ² + K²) / (h (kₙ² + K²) − K)
  // quadrature nodes of the integral form: k, weight, (k+K)/Δ, (k+K)/(k−K), e^{−2kh}
  std::vector<double> qk_, qw_, qc1_, qc2_, qb_;
  std::vector<double> edges_;  // the panels' ends
  double L_ = 0.0;             // upper limit of the nodes
};

}  // namespace seaway::hydro
