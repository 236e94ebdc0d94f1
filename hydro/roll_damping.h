#pragma once
// Viscous roll damping by Ikeda's component method (Ikeda, Himeno & Tanaka 1978, "A prediction
// method for ship roll damping", Univ. Osaka Prefecture report 00405; summarised in Himeno
// 1981, Univ. Michigan report 239). Implemented components (equivalent linear B44 about G for
// a roll amplitude φ_a [N m s/rad]):
//  - skin friction (Kato 1958, with Ikeda's speed correction):
//      B_F0 = (4/3π) ρ S r_f³ φ_a ω C_f,  r_f = [(0.887 + 0.145 C_B) S/L + 2 OG]/π,
//      C_f = 1.328 (3.22 r_f² φ_a² ω/ν)^{−1/2} (laminar, model scale),  B_F = B_F0 (1 + 4.1
//      U/(ωL));
//  - hull lift at forward speed (Ikeda et al. 1978):
//      B_L = ½ ρ S_L U k_N l_0 l_R [1 + 1.4 OG/l_R + 0.7 OG²/(l_0 l_R)],
//      S_L = L d, k_N = 2π d/L + κ(4.1 B/L − 0.045), κ = 0 (C_M ≤ 0.92), 0.1 (≤ 0.97), 0.3,
//      l_0 = 0.3 d, l_R = 0.5 d;
//  - eddy making of the naked hull (Ikeda 1978, "On eddy making component of roll damping force
//    on naked hull", Univ. Osaka Prefecture report 00403; J. SNAJ 142), per section from its
//    Lewis form (H₀ = half beam / draft, σ = area / (beam · draft), lewis_form()):
//      B'_E0 = (4/3π) ρ d⁴ ω φ_a C_R,
//      C_R = (r_max/d)² C_p [(1 − f₁R/d)(1 − OG/d − f₁R/d) + f₂ (H₀ − f₁R/d)²]  (≥ 0),
//      f₁ = ½[1 + tanh 20(σ − 0.7)],  f₂ = ½(1 − cos πσ) − 1.5(1 − e^{−5(1−σ)}) sin² πσ,
//      C_p = ½(0.87 e^{−γ} − 4 e^{−0.187γ} + 3),
//      γ = √π f₃ (r_max + 2M/H √(A² + B²)) / (2d (1 − OG/d) √(H₀′σ′)),
//      H₀′ = H₀/(1 − OG/d), σ′ = (σ − OG/d)/(1 − OG/d), f₃ = 1 + 4 e^{−1.65·10⁵ (1−σ)²},
//    r_max the largest distance from the waterline centre O to the Lewis contour (at the keel,
//    ψ = 0, or at the bilge, cos 2ψ = a₁(1 + a₃)/(4a₃)), A, B, H the Lewis-form velocity terms
//    there, R the bilge radius 2d √(H₀(σ − 1)/(π − 4)) (at most d when H₀ ≥ 1, else at most B/2);
//    summed over the stations (strip widths), and at speed reduced by
//      B_E / B_E0 = (0.04 ωL/U)² / (1 + (0.04 ωL/U)²);
// with OG the distance of G BELOW the waterline (Ikeda's sign). The eddy moment is quadratic in
// the roll velocity (½ρd⁴C_R |φ̇|φ̇ per unit length); like the friction it is given here as its
// equivalent linear value at φ_a. Not implemented: bilge keels (none on the bundled hulls). The
// wave (potential) part is the strip theory's own B44 and is not repeated here.
// Validity: conventional hull forms, 0.5 < C_B < 0.85 nominally, Fn ≲ 0.3.

#include <vector>

namespace seaway::buoyancy {
struct Hull;
}

namespace seaway::hydro {

struct HullStations;

struct RollDampingInput {
  double rho = 1025.0, nu = 1.19e-6;  ///< [kg/m³], kinematic viscosity [m²/s]
  double length_m = 0.0, beam_m = 0.0, draft_m = 0.0;
  double block_coefficient = 0.0, midship_coefficient = 0.0;
  double wetted_area_m2 = 0.0;
  double og_m = 0.0;  ///< G below the waterline [m] (negative: above)
  /// The immersed sections for the eddy-making component (none: no eddy part).
  struct Station {
    double width_m = 0.0;      ///< strip width [m]
    double half_beam_m = 0.0;  ///< at the waterline [m]
    double draft_m = 0.0;      ///< [m]
    double area_m2 = 0.0;      ///< immersed area (both halves) [m²]
  };
  std::vector<Station> stations;
};

/// Lewis form of a section with half-beam/draft H₀ and area coefficient σ: the map
/// z = M(ζ + a₁/ζ + a₃/ζ³) of the unit circle with B/2 = M(1 + a₁ + a₃), d = M(1 − a₁ + a₃)
/// (Lewis 1929; Journée & Massie 2001 §3). `valid` is false when (H₀, σ) has no simple Lewis
/// contour (the map's derivative vanishes outside the unit circle); a₁, a₃ are then those of
/// the nearest σ that has one.
struct LewisForm {
  double a1 = 0.0, a3 = 0.0;
  bool valid = true;
};
LewisForm lewis_form(double H0, double sigma);

/// Ikeda's sectional eddy-making coefficient C_R (≥ 0) for a section of half beam/draft H₀, area
/// coefficient σ, draft d and G a depth OG below the waterline.
double eddy_coefficient(double H0, double sigma, double draft_m, double og_m);

struct RollDampingComponents {
  double friction = 0.0, lift = 0.0, eddy = 0.0;
  double total() const { return friction + lift + eddy; }
};

RollDampingInput roll_damping_input(const buoyancy::Hull& hull, const HullStations& hs);

/// Equivalent linear components at encounter frequency ω [rad/s], speed U [m/s], amplitude φ_a.
RollDampingComponents ikeda_roll_damping(const RollDampingInput& in, double omega, double U,
                                         double roll_amplitude_rad);

}  // namespace seaway::hydro
