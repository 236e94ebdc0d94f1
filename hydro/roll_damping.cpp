#include "hydro/roll_damping.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "buoyancy/hull.h"
#include "hydro/hull_sections.h"

namespace seaway::hydro {

namespace {
constexpr double kPi = std::numbers::pi;

// a₁, a₃ of the Lewis form through (H₀, σ) (the root with a₃ → 0 for the semicircle); false when
// the quadratic has no real root.
bool lewis_coefficients(double H0, double sigma, double& a1, double& a3) {
  const double c = (H0 - 1.0) / (H0 + 1.0);
  const double k = 4.0 * sigma / kPi * (1.0 - c * c) + c * c;
  const double disc = 3.0 - 2.0 * k;
  if (disc < 0.0) return false;
  a3 = (-k + std::sqrt(disc)) / (k + 3.0);
  a1 = c * (1.0 + a3);
  return true;
}

// A simple contour: dz/dζ = M(1 − a₁/ζ² − 3a₃/ζ⁴) has no zero with |ζ| > 1, i.e. both roots s
// of s² − a₁s − 3a₃ = 0 (s = ζ²) lie in the closed unit disc.
bool lewis_simple(double a1, double a3) {
  const std::complex<double> r = std::sqrt(std::complex<double>(a1 * a1 + 12.0 * a3, 0.0));
  return std::abs(0.5 * (a1 + r)) <= 1.0 + 1e-12 && std::abs(0.5 * (a1 - r)) <= 1.0 + 1e-12;
}

// distance from O to the Lewis contour at parameter ψ (ψ = 0 keel, π/2 waterline), per unit M
double lewis_radius(double a1, double a3, double psi) {
  const double y = (1.0 + a1) * std::sin(psi) - a3 * std::sin(3.0 * psi);
  const double z = (1.0 - a1) * std::cos(psi) + a3 * std::cos(3.0 * psi);
  return std::hypot(y, z);
}
}  // namespace

LewisForm lewis_form(double H0, double sigma) {
  LewisForm f;
  auto ok = [&](double s) {
    double a1 = 0.0, a3 = 0.0;
    if (!lewis_coefficients(H0, s, a1, a3) || !lewis_simple(a1, a3)) return false;
    f.a1 = a1;
    f.a3 = a3;
    return true;
  };
  if (ok(sigma)) return f;
  f.valid = false;
  // the nearest area coefficient with a simple contour (σ ∈ (0, 1])
  for (int i = 1; i <= 1000; ++i) {
    const double d = 1e-3 * i;
    if (sigma + d <= 1.0 && ok(sigma + d)) return f;
    if (sigma - d > 0.0 && ok(sigma - d)) return f;
  }
  f.a1 = (H0 - 1.0) / (H0 + 1.0);  // no simple Lewis form near: the two-parameter ellipse
  f.a3 = 0.0;
  return f;
}

double eddy_coefficient(double H0, double sigma, double d, double og) {
  if (!(H0 > 0.0 && sigma > 0.0 && d > 0.0)) return 0.0;
  sigma = std::min(sigma, 1.0);
  const double q = og / d;  // OG/d, G below the waterline positive
  if (q >= 1.0) return 0.0;
  const double H0p = H0 / (1.0 - q), sigp = (sigma - q) / (1.0 - q);
  if (!(sigp > 0.0)) return 0.0;
  const LewisForm lf = lewis_form(H0, sigma);
  const double a1 = lf.a1, a3 = lf.a3;
  const double M = H0 * d / (1.0 + a1 + a3);
  // the largest radius: at the keel (ψ = 0) or at the bilge (cos 2ψ = a₁(1 + a₃)/(4a₃))
  double psi = 0.0, rmax = lewis_radius(a1, a3, 0.0);
  if (a3 != 0.0) {
    const double cb = a1 * (1.0 + a3) / (4.0 * a3);
    if (std::abs(cb) <= 1.0) {
      const double p2 = 0.5 * std::acos(cb), r2 = lewis_radius(a1, a3, p2);
      if (r2 > rmax) {
        psi = p2;
        rmax = r2;
      }
    }
  }
  rmax *= M;
  const double A =
      -2.0 * a3 * std::cos(5.0 * psi) + a1 * (1.0 - a3) * std::cos(3.0 * psi) +
      ((6.0 - 3.0 * a1) * a3 * a3 + (a1 * a1 - 3.0 * a1) * a3 + a1 * a1) * std::cos(psi);
  const double B =
      -2.0 * a3 * std::sin(5.0 * psi) + a1 * (1.0 - a3) * std::sin(3.0 * psi) +
      ((6.0 + 3.0 * a1) * a3 * a3 + (3.0 * a1 + a1 * a1) * a3 + a1 * a1) * std::sin(psi);
  const double H = 1.0 + a1 * a1 + 9.0 * a3 * a3 +
                   2.0 * a1 * (1.0 - 3.0 * a3) * std::cos(2.0 * psi) -
                   6.0 * a3 * std::cos(4.0 * psi);
  const double f3 = 1.0 + 4.0 * std::exp(-1.65e5 * (1.0 - sigma) * (1.0 - sigma));
  const double gamma = std::sqrt(kPi) * f3 * (rmax + 2.0 * M / H * std::hypot(A, B)) /
                       (2.0 * d * (1.0 - q) * std::sqrt(H0p * sigp));
  const double cp = 0.5 * (0.87 * std::exp(-gamma) - 4.0 * std::exp(-0.187 * gamma) + 3.0);
  const double f1 = 0.5 * (1.0 + std::tanh(20.0 * (sigma - 0.7)));
  const double s2 = std::sin(kPi * sigma);
  const double f2 =
      0.5 * (1.0 - std::cos(kPi * sigma)) - 1.5 * (1.0 - std::exp(-5.0 * (1.0 - sigma))) * s2 * s2;
  // bilge radius (Ikeda's estimate from H₀ and σ), capped by the draft or the half beam
  double R = sigma < 1.0 ? 2.0 * d * std::sqrt(H0 * (sigma - 1.0) / (kPi - 4.0)) : 0.0;
  if (H0 >= 1.0)
    R = std::min(R, d);
  else
    R = std::min(R, H0 * d);
  const double r = f1 * R / d;
  const double cr =
      (rmax / d) * (rmax / d) * cp * ((1.0 - r) * (1.0 - q - r) + f2 * (H0 - r) * (H0 - r));
  return std::max(cr, 0.0);
}

RollDampingInput roll_damping_input(const buoyancy::Hull& hull, const HullStations& hs) {
  RollDampingInput in;
  in.rho = hull.water_density_kg_m3;
  in.nu = hull.drag.kinematic_viscosity_m2_s;
  in.length_m = hs.waterline_length_m;
  double bmax = 0.0, dmax = 0.0, amax = 0.0;
  for (const auto& s : hs.sections) {
    bmax = std::max(bmax, 2.0 * s.half_beam());
    dmax = std::max(dmax, s.draft());
    amax = std::max(amax, s.area());
  }
  in.beam_m = bmax;
  in.draft_m = dmax;
  const double vol = hs.hydrostatics.volume_m3;
  in.block_coefficient = bmax * dmax > 0 ? vol / (in.length_m * bmax * dmax) : 0.0;
  in.midship_coefficient = bmax * dmax > 0 ? amax / (bmax * dmax) : 0.0;
  in.wetted_area_m2 = hs.hydrostatics.wetted_area_m2;
  in.og_m = -hs.z_g_m;
  for (std::size_t i = 0; i < hs.sections.size(); ++i) {
    const auto& s = hs.sections[i];
    if (s.nodes.size() < 2) continue;
    in.stations.push_back({hs.weight_m[i], s.half_beam(), s.draft(), s.area()});
  }
  return in;
}

RollDampingComponents ikeda_roll_damping(const RollDampingInput& in, double w, double U,
                                         double phi_a) {
  RollDampingComponents c;
  const double L = in.length_m, B = in.beam_m, d = in.draft_m, S = in.wetted_area_m2;
  if (!(L > 0 && B > 0 && d > 0 && w > 0 && phi_a > 0)) return c;
  // friction (Kato; Ikeda, Himeno & Tanaka 1978)
  const double rf = ((0.887 + 0.145 * in.block_coefficient) * S / L + 2.0 * in.og_m) / kPi;
  if (rf > 0.0) {
    const double cf = 1.328 / std::sqrt(3.22 * rf * rf * phi_a * phi_a * w / in.nu);
    const double bf0 = 4.0 / (3.0 * kPi) * in.rho * S * rf * rf * rf * phi_a * w * cf;
    c.friction = bf0 * (1.0 + 4.1 * U / (w * L));
  }
  // lift (Ikeda et al. 1978)
  if (U > 0.0) {
    const double cm = in.midship_coefficient;
    const double kappa = cm <= 0.92 ? 0.0 : (cm <= 0.97 ? 0.1 : 0.3);
    const double kn = 2.0 * kPi * d / L + kappa * (4.1 * B / L - 0.045);
    const double l0 = 0.3 * d, lr = 0.5 * d, og = in.og_m;
    c.lift =
        0.5 * in.rho * L * d * U * kn * l0 * lr * (1.0 + 1.4 * og / lr + 0.7 * og * og / (l0 * lr));
  }
  // eddy making (Ikeda 1978), summed over the strips, reduced at speed
  double be0 = 0.0;
  for (const auto& st : in.stations) {
    const double ds = st.draft_m;
    if (!(ds > 0.0 && st.half_beam_m > 0.0 && st.area_m2 > 0.0)) continue;
    const double H0 = st.half_beam_m / ds, sigma = st.area_m2 / (2.0 * st.half_beam_m * ds);
    be0 += 4.0 / (3.0 * kPi) * in.rho * ds * ds * ds * ds * w * phi_a *
           eddy_coefficient(H0, sigma, ds, in.og_m) * st.width_m;
  }
  const double k = U > 0.0 ? 0.04 * w * L / U : 0.0;  // 0.04 K, K = ωL/U
  c.eddy = U > 0.0 ? be0 * k * k / (1.0 + k * k) : be0;
  return c;
}

}  // namespace seaway::hydro
