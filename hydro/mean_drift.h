#pragma once
// Mean (second-order, time-averaged) wave drift forces in regular waves from the solved
// potentials of the 3D panel method (hydro/panel_method.h, PanelMethodOptions::keep_potentials,
// drift_input()), deep water or finite depth, zero speed, per heading and frequency, for the body
// fixed and freely floating. Per unit wave amplitude squared [N/m², N m/m²], world axes at
// equilibrium, about the panel method's reference point. Time dependence e^{iωt}; the time average
// of Re{a e^{iωt}} Re{b e^{iωt}} is ½ Re(a b*). The derivations are in docs/physics.md, "Mean
// drift".
//
// The disturbance potential φ_D = φ_S + Σ_j iω ξ_j φ_j (scattered plus radiated with the motion
// ξ; fixed body: ξ = 0). Free body: ξ = [−ω²(M + A) + iωB + C]⁻¹ (X_FK + X_sc), M the rigid-body
// mass matrix and C the hydrostatic stiffness (both given, about the reference point, world
// axes), A, B and the excitation from the same panel solution (no viscous damping).
//
// Far field (Maruo 1960, "The drift of a body floating on waves", J. Ship Res. 4:1; Newman 1967,
// "The drift force and moment on ships in waves", J. Ship Res. 11:51): with the Kochin function
// H(θ) = ∫_S (∂φ_D/∂n E − φ_D ∂E/∂n) dS, E = e^{Kζ + iK(ξ cos θ + η sin θ)}, the far field is
// φ_D ~ (ig/ω) e^{Kz} f(θ) e^{−iKr}/√r, f = (ω/g) √(K/2π) e^{iπ/4} H, and with the incident
// elevation e^{−iK(x cos β + y sin β)} of unit amplitude, from the mean momentum and angular
// momentum fluxes through a far control cylinder (stationary phase for the incident ×
// disturbance terms, which appear only in the forward direction θ = β):
//   F_x = −(ρg/4) [∫₀^{2π} |f|² cos θ dθ + 2 √(2π/K) cos β Re(e^{−iπ/4} f(β))],
//   F_y = −(ρg/4) [∫₀^{2π} |f|² sin θ dθ + 2 √(2π/K) sin β Re(e^{−iπ/4} f(β))],
//   M_z = (ρg/K) [¼ ∫₀^{2π} Im(f′ f*) dθ − ½ √(2π/K) Re(i e^{−iπ/4} f′(β))].
// Finite depth h (DriftInput::depth_m): k₀ tanh k₀h = K replaces K in the phases and the
// stationary-phase factors, E = Z(ζ) e^{ik₀(ξ cos θ + η sin θ)} with Z = cosh k₀(ζ+h)/cosh k₀h,
// f = (ω/g) c/√(2πk₀) e^{iπ/4} H with c = k₀²/(K + h k₀² sech² k₀h) (G's far field −2πi c Z Z
// H₀⁽²⁾(k₀R)), and the depth integral of every momentum and angular-momentum flux of waves with
// the structure Z multiplies the deep formulas above by γ = 1 + 2k₀h/sinh 2k₀h (= 2c_g/c_p):
//   F_x = −(γρg/4)[∫|f|² cos θ dθ + 2√(2π/k₀) cos β Re(e^{−iπ/4} f(β))],  M_z = (γρg/k₀)[…];
// the near field takes φ_I = (ig/ω) Z(z) e^{−ik₀(…)} and ∇φ_I = (−ik₀ cos β, −ik₀ sin β, k₀ tanh
// k₀(z+h)) φ_I, otherwise unchanged (docs/physics.md "Mean drift in finite depth").
// Energy conservation (no damping but radiation) makes ∫|f|² dθ + 2√(2π/K) Re(e^{−iπ/4} f(β))
// vanish (the optical theorem); its size relative to ∫|f|² is reported as a check, and with it
// F_x = (ρg/4) ∫|f|² (cos β − cos θ) dθ, the form Newman (1967) gives.
// H(θ) by 9 points per panel, φ_D linear on it (φ_D(c) + ∇_t φ_D · (q − c), the gradient below)
// and ∂φ_D/∂n exact at each point; f′(θ) from f's trigonometric interpolant on the θ grid.
//
// Near field (Pinkster 1980, "Low frequency second order wave exciting forces on floating
// structures", thesis TU Delft, ch. 3; Pinkster & van Oortmerssen 1977), all six components:
//   F = −¼ρg ∮_WL |ζ_r|² n/|n_h| dl + ¼ρ ∫_S |∇φ|² n dS + ½ρ ∫_S Re{X · conj(iω∇φ)} n dS
//       + ½ Re{α × conj(F⁽¹⁾)} + F_V,
// n into the fluid, n_h its horizontal part, φ = φ_I + φ_D the total potential,
// ζ_r = −(iω/g)φ − X₃ the relative elevation on the waterline, X = ξ + α × (x − x_ref) the
// first-order displacement, F⁽¹⁾ = −ω² M ξ (inertia); moments alike with (x − x_ref) × n and
// α × M⁽¹⁾; moments about the body's moving reference point, world axes. F_V (Pinkster's term V)
// is the mean hydrostatic force of the second-order part of the rotation, R = e^{[α×]} ≈ I + Ω +
// ½Ω² (the rotation vector; Ω r = α × r), with Q = mean ½Ω² = ½(S − tr S I), S_ij = ½Re(α_i α_j*):
//   F_V = −ρg ẑ ∫_W (Q r)₃ dA,
//   M_V = ρg V r_B × (Q ẑ) − ρg ∫_W (Q r)₃ (r × ẑ) dA − Q M⁽⁰⁾,  M⁽⁰⁾ = ρg V r_B × ẑ,
// r = x − x_ref, W the waterplane, V and r_B the displaced volume and its centroid (the
// derivation: docs/physics.md "Pinkster's term V"; V, r_B and the waterplane moments from the
// wetted panels by the divergence theorem, exact on flat panels). Heave, roll and pitch (its
// horizontal force vanishes identically; its yaw moment with the body at equilibrium, r_B under
// the reference point). ∇φ on a constant panel: the tangential part by
// weighted least squares of φ over the neighbouring panels (the 8 nearest with normals within
// 72°), the normal part from the boundary condition; ∇φ_I analytically. First order in the
// panel size.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/frames.h"

namespace seaway::hydro {

/// What the drift needs from a panel solution (hydro/panel_method.h: drift_input(), from a
/// PanelResult solved with keep_potentials), plain data.
struct DriftInput {
  std::vector<std::array<Eigen::Vector3d, 3>> panel_vertices;  ///< body panels, world axes [m]
  /// per ω: Nb × (6 + headings): radiation φ_j (unit velocity), then scattered φ_S per heading
  std::vector<Eigen::MatrixXcd> body_potentials;
  Eigen::Vector3d ref_W = Eigen::Vector3d::Zero();  ///< reference point [m]
  std::vector<double> omegas_rad_s, headings_rad;
  double density_kg_m3 = 1025.0, gravity_m_s2 = 9.81;
  double depth_m = 0.0;  ///< water depth h [m]: ≤ 0 or ∞ deep water; the seabed z = −h
};

struct MeanDriftOptions {
  int far_field_angles = 360;  ///< θ points of the Kochin integrals (trapezoidal, periodic)
  bool near_field = true;      ///< also the pressure integration (costs the gradients)
  /// Free body: M and C about the reference point in world axes. Without them (has_mass
  /// false) only the fixed body is computed.
  bool has_mass = false;
  Matrix6d mass = Matrix6d::Zero(), stiffness = Matrix6d::Zero();
  /// Pinkster's term V (the second-order rotation's hydrostatic force) in the free body's near
  /// field; false leaves it out (a comparison: docs/validation.md §6d).
  bool second_order_rotation = true;
  /// Prescribed motions [heading][ω] (per unit amplitude; tests and studies of a body moved on a
  /// given path): when not empty the "free" table uses them instead of the equation of motion,
  /// and term IV's first-order wrench is the pressure's, X − (−ω²A + iωB) ξ − C ξ (C =
  /// `stiffness`; has_mass must be true, `mass` is not used).
  std::vector<std::vector<Vector6c>> prescribed_motions;
  /// false: no incident wave (nor the scattered one): the radiation of the prescribed motions
  /// alone (with prescribed_motions).
  bool incident_wave = true;
};

/// One body condition's drift, [heading][ω] (the panel result's axes).
struct DriftTable {
  /// far field: surge, sway, yaw filled (indices 0, 1, 5); heave, roll, pitch 0
  std::vector<std::vector<Vector6d>> far_field;
  /// far field in the energy-conserving form F_x = (ρg/4)∫|f|²(cos β − cos θ)dθ (likewise
  /// F_y; yaw as far_field): the interference term replaced by the optical theorem
  std::vector<std::vector<Vector6d>> far_field_conserving;
  /// near field, all six (empty when near_field is off)
  std::vector<std::vector<Vector6d>> near_field;
  /// its term V alone (included in near_field; zero for the fixed body)
  std::vector<std::vector<Vector6d>> near_field_rotation;
  /// optical-theorem residual |∫|f|² + 2√(2π/K) Re(e^{−iπ/4} f(β))| / ∫|f|² (check)
  std::vector<std::vector<double>> energy_residual;
  /// the motions used, per unit amplitude [m/m, rad/m] (zero for the fixed body)
  std::vector<std::vector<Vector6c>> motions;
};

struct MeanDrift {
  DriftTable fixed, free;  ///< free empty without mass properties
};

/// Throws Error naming `where` when the input has no potentials (or not one set per ω).
MeanDrift mean_drift(const DriftInput& in, const MeanDriftOptions& d, const std::string& where);

}  // namespace seaway::hydro
