#pragma once
// The one batched wave-kinematics query (WaveField::kinematics): for n points in structure of
// arrays, in one pass over the components,
//   η = Σ a_i cos ψ_i,                     ∇η = −Σ a_i k_i sin ψ_i,
//   u = Σ a_i ω_i Zu_i(z') cos ψ_i d_i,    w = Σ a_i ω_i Zw_i(z') sin ψ_i,
//   ∂u/∂t = Σ a_i ω_i² Zu_i(z') sin ψ_i d_i, ∂w/∂t = −Σ a_i ω_i² Zw_i(z') cos ψ_i,
//   p = ρ g [Σ a_i Zp_i(z') cos ψ_i − z] below the surface, 0 at and above it,
// ψ_i = k_i (d_i · x) − ω_i t + φ_i, with the vertical profiles of linear (Airy) theory
//   Zp = cosh(k(z'+h))/cosh(kh), Zu = cosh(k(z'+h))/sinh(kh), Zw = sinh(k(z'+h))/sinh(kh)
// (all e^{k z'} in deep water) at the Wheeler-stretched depth z' = h (z − η)/(h + η)
// (deep water z' = z − η), clamped to [−h, 0]: above the surface the surface value.
// Sources: Dean & Dalrymple (1991) ch. 3–4; Wheeler (1970); shared/reference/README.md,
// "Linear incident pressure". Valid for small steepness a k ≪ 1. A ramp r(t) of the field
// scales every wave part (∂/∂t of r u adds ṙ u). Gerstner fields: η and ∇η of the displaced
// surface, the rest at the undisplaced position (WaveField's scalar queries).
//
// Two implementations, one formula:
//  - the scalar reference (WaveField::kinematics_reference): double precision, std:: trig;
//    WaveField's scalar queries velocity(), acceleration() and pressure() are this reference
//    at one point;
//  - the SIMD kernel (AVX2 + FMA, chosen at run time; ocean/wave_kernel_avx2.cpp): the phase
//    in double, reduced by multiples of π in double; sin, cos (Taylor degree 11/12 on
//    [−π/2, π/2]) and exp (2^n · Taylor degree 6) in float, 8 points per register; sums in
//    float. |error| ≤ 1e-6 of Σa (η, p/ρg), Σak (∇η), Σaω (u), Σaω² (∂u/∂t) — measured ≈ 2e-7
//    (tests/ocean/wave_kinematics_test.cpp).
#include <cstddef>

namespace seaway::ocean {

/// Points in, quantities out (structure of arrays, n entries each). A null output is not
/// computed; velocity and acceleration are all three components or none. z is needed for
/// velocity, acceleration and pressure.
struct KinematicsBatch {
  std::size_t n = 0;
  const double* x = nullptr;  ///< world x (east) [m]
  const double* y = nullptr;  ///< world y (north) [m]
  const double* z = nullptr;  ///< height above the mean level [m]
  double* eta = nullptr;      ///< free-surface elevation η [m]
  double* slope_x = nullptr;  ///< ∂η/∂x [-]
  double* slope_y = nullptr;  ///< ∂η/∂y [-]
  double* u = nullptr;        ///< orbital velocity, east [m/s]
  double* v = nullptr;        ///< orbital velocity, north [m/s]
  double* w = nullptr;        ///< orbital velocity, up [m/s]
  double* ax = nullptr;       ///< local acceleration ∂u/∂t, east [m/s²]
  double* ay = nullptr;       ///< ∂v/∂t [m/s²]
  double* az = nullptr;       ///< ∂w/∂t [m/s²]
  double* p = nullptr;        ///< incident gauge pressure [Pa] (hydrostatic + Froude–Krylov)
};

}  // namespace seaway::ocean
