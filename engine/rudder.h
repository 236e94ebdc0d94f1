#pragma once
// Rudder normal force (no Bullet types: body-frame vectors in, body-frame force out).
//   F_N = ½ ρ A_R U_R² C_N(α_R),  C_N = f_α sin α_R,  f_α = 6.13 Λ/(Λ + 2.25)
//   (Fujii & Tuda 1961, as used by the MMG standard method, Yasukawa & Yoshimura 2015),
//   Λ = span²/area the geometric aspect ratio, α_R = δ + atan2(v_R, u_R) the effective angle
//   (v_R > 0 to port: a rudder moving to port meets the flow like a port helm; see rudder_force).
// Stall: past the stall angle α_s, C_N falls over 5° to the flat-plate value 1.1 sin α
// (post-stall normal-force coefficient of a flat plate, e.g. Hoerner 1965, Fluid-Dynamic
// Drag, ch. 3) — a smooth drop, not a fit to any particular section.
// Inflow with the propeller slipstream (MMG, Yasukawa & Yoshimura 2015, eq. 21–23):
//   u_R = ε u_P √(η_R {1 + κ (√(1 + 8 K_T/(π J²)) − 1)}² + (1 − η_R)),
//   η_R = D/span (share of the rudder in the slipstream, ≤ 1), κ ≈ 0.5, ε ≈ 1.
// Sign convention: δ > 0 moves the trailing edge to port and turns the ship to port
// (positive yaw about body z up).
#include <Eigen/Core>

namespace seaway::engine {

struct RudderGeometry {
  double area_m2 = 0.0;
  double span_m = 0.0;
  double stall_angle_rad = 0.61;  ///< ≈ 35°
};

/// Normal-force coefficient C_N(α) for aspect ratio Λ and stall angle (odd in α).
double rudder_normal_coefficient(double alpha_rad, double aspect_ratio, double stall_angle_rad);

/// Longitudinal inflow speed at the rudder [m/s] including the propeller slipstream, from the
/// propeller's advance speed u_P [m/s], K_T and J; propeller diameter D [m]. Without a
/// propeller (kt ≤ 0 or J → ∞) it is u_P.
double slipstream_inflow(double u_p, double kt, double J, double diameter_m, double span_m,
                         double kappa = 0.5);

/// Rudder force in body axes [N] for rudder angle delta [rad]. (u_r, v_r) [m/s] is the
/// velocity of the rudder through the water in body axes (x forward, y port), with u_r
/// already including the slipstream: u_r > 0 going ahead. Effective angle
/// α = δ + atan2(v_r, u_r) (a rudder moving to port meets the flow like a port helm); the
/// force is −F_N (sin δ, cos δ, 0): to starboard for α > 0, with the drag part −F_N sin δ.
Eigen::Vector3d rudder_force(const RudderGeometry& g, double delta_rad, double u_r, double v_r,
                             double density_kg_m3);

}  // namespace seaway::engine
