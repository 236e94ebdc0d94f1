#pragma once
// The analytic mean drift of a bottom-mounted vertical circular cylinder in deep water, per unit
// wave amplitude squared [N/m²], along the wave's direction of travel (shared by the panel
// method's drift test, tests/hydro/mean_drift_slow_test.cpp, and the time-domain drift test,
// tests/sim/cylinder_drift_slow_test.cpp). Its field e^{kz} matches deep water exactly;
// incident elevation e^{−ik(x cos β + y sin β)}, e^{iωt}. MacCamy & Fuchs (1954): the scattered
// elevation is −Σ_m ε_m (−i)^m [J_m′(ka)/H_m⁽²⁾′(ka)] H_m⁽²⁾(kr) cos m(θ − β) (ε_0 = 1,
// ε_m = 2), so far away ζ_S ~ f(θ) e^{−ikr}/√r with
//   f(θ) = −√(2/(πk)) e^{iπ/4} Σ_m ε_m c_m cos m(θ − β),  c_m = J_m′(ka)/H_m⁽²⁾′(ka),
// and the mean drift along β is Havelock's (1940) far-field result
//   F̄ = (ρ g A²/4) ∫₀^{2π} |f|² (1 − cos(θ − β)) dθ
// (mean momentum flux of the scattered waves, the forward interference term written with the
// optical theorem). The trapezoidal rule is exact for this trigonometric polynomial; the series
// converges once m > ka + 10. Implemented here, independently of the panel code.
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace seaway::testing {

inline double cylinder_drift_analytic(double ka, double a, double rho = 1025.0, double g = 9.81) {
  using cd = std::complex<double>;
  constexpr double kPi = std::numbers::pi;
  const double k = ka / a;
  const int M = int(ka) + 25;
  std::vector<cd> c(M + 1);
  for (int m = 0; m <= M; ++m) {
    // J_m′ = (J_{m−1} − J_{m+1})/2, likewise Y; H⁽²⁾ = J − iY
    auto J = [&](int n) {
      return n < 0 ? std::pow(-1.0, n) * std::cyl_bessel_j(-n, ka) : std::cyl_bessel_j(n, ka);
    };
    auto Y = [&](int n) {
      return n < 0 ? std::pow(-1.0, n) * std::cyl_neumann(-n, ka) : std::cyl_neumann(n, ka);
    };
    const double jp = 0.5 * (J(m - 1) - J(m + 1)), yp = 0.5 * (Y(m - 1) - Y(m + 1));
    c[m] = jp / cd(jp, -yp);
  }
  const int nt = 4 * M + 8;
  double F = 0.0;
  for (int t = 0; t < nt; ++t) {
    const double psi = 2 * kPi * t / nt;
    cd s = 0.0;
    for (int m = 0; m <= M; ++m) s += (m == 0 ? 1.0 : 2.0) * c[m] * std::cos(m * psi);
    const double f2 = 2.0 / (kPi * k) * std::norm(s);
    F += f2 * (1.0 - std::cos(psi)) * (2 * kPi / nt);
  }
  return rho * g / 4.0 * F;
}

// The bottom-mounted cylinder in water of depth h (MacCamy & Fuchs 1954 in finite depth: the
// field is the deep one's angular series with k₀ tanh k₀h = ω²/g and the vertical structure
// Z(z) = cosh k₀(z+h)/cosh k₀h, exactly, since the cylinder spans the depth). Two independent
// evaluations of the mean drift along β per unit amplitude squared [N/m²], from the same series:
//
// near field (Pinkster's pressure integration, fixed body: the waterline term and ½ρ|∇φ|² on the
// wall; the wall's velocity is tangential and vertical), with the total elevation on the wall
// η(θ) = Σ ε_m (−i)^m [J_m(k₀a) − J_m′(k₀a) H_m(k₀a)/H_m′(k₀a)] cos m(θ − β) and φ = (ig/ω) Z η:
//   F̄ = ∮ [−¼ρg|η|² + ¼ρ (g/ω)² (I_c |η′|²/a² + k₀² I_s |η|²)] cos(θ − β) a dθ,
//   I_c = ∫_{−h}^0 Z² dz = (h/2 + sinh 2k₀h / 4k₀)/cosh² k₀h,  I_s = ∫ (Z′/k₀)² dz = (−h/2 + sinh
//   2k₀h / 4k₀)/cosh² k₀h;
//
// far field (Havelock's form with the depth-integrated momentum flux): γ (ρg/4) ∫|f|²(1 − cos(θ −
// β)) dθ with γ = 1 + 2k₀h/sinh 2k₀h (= 2c_g/c_p) and f the deep formula's with k₀.
inline double standing_cylinder_drift_near(double ka, double a, double h, double rho = 1025.0,
                                           double g = 9.81) {
  using cd = std::complex<double>;
  constexpr double kPi = std::numbers::pi;
  const double k = ka / a, w2 = g * k * std::tanh(k * h);
  const int M = int(ka) + 25;
  auto J = [&](int n) {
    return n < 0 ? std::pow(-1.0, n) * std::cyl_bessel_j(-n, ka) : std::cyl_bessel_j(n, ka);
  };
  auto Y = [&](int n) {
    return n < 0 ? std::pow(-1.0, n) * std::cyl_neumann(-n, ka) : std::cyl_neumann(n, ka);
  };
  std::vector<cd> c(M + 1);  // ε_m (−i)^m [J_m − J_m′ H_m / H_m′]
  for (int m = 0; m <= M; ++m) {
    const double jp = 0.5 * (J(m - 1) - J(m + 1)), yp = 0.5 * (Y(m - 1) - Y(m + 1));
    const cd H(J(m), -Y(m)), Hp(jp, -yp);
    c[m] = (m == 0 ? 1.0 : 2.0) * std::pow(cd(0.0, -1.0), m) * (J(m) - jp * H / Hp);
  }
  const double ch2 = std::cosh(k * h) * std::cosh(k * h), s2 = std::sinh(2 * k * h) / (4 * k);
  const double Ic = (0.5 * h + s2) / ch2, Is = (-0.5 * h + s2) / ch2;
  const int nt = 4 * M + 8;
  double F = 0.0;
  for (int t = 0; t < nt; ++t) {
    const double psi = 2 * kPi * t / nt;
    cd eta = 0.0, deta = 0.0;
    for (int m = 0; m <= M; ++m) {
      eta += c[m] * std::cos(m * psi);
      deta += -double(m) * c[m] * std::sin(m * psi);
    }
    const double q =
        -0.25 * rho * g * std::norm(eta) +
        0.25 * rho * (g * g / w2) * (Ic * std::norm(deta) / (a * a) + k * k * Is * std::norm(eta));
    F += q * std::cos(psi) * a * (2 * kPi / nt);
  }
  return F;
}

inline double standing_cylinder_drift_far(double ka, double a, double h, double rho = 1025.0,
                                          double g = 9.81) {
  const double kh = ka / a * h;
  const double gamma = 1.0 + 2.0 * kh / std::sinh(2.0 * kh);
  return gamma * cylinder_drift_analytic(ka, a, rho, g);
}

}  // namespace seaway::testing
