#pragma once
// seaway's 3D linear potential-flow panel method at zero forward speed, frequency domain, deep
// or finite depth: radiation in six modes and diffraction for given headings on the wetted surface
// of a hull mesh at its calm-water equilibrium, filling a hydro::Database (method kPanelMethod).
//
// Formulation (default, `potential_formulation`): Green's second identity for the potential,
// constant φ_j and ∂φ/∂n on each wetted triangle, collocated at the centroids (the potential
// formulation of WAMIT: Lee & Newman 2005, "Computation of wave effects using the panel
// method"; Newman 1977 "Marine Hydrodynamics" §4.17; Hess & Smith 1964 for the panels):
//   2π φ(x_i) − Σ_j φ_j ∫_{S_j} ∂G/∂n_ξ dS = −Σ_j (∂φ/∂n)_j ∫_{S_j} G dS   (n into the fluid).
// Alternative (`potential_formulation = false`): a source distribution σ_j,
//   φ(x) = −(1/4π) Σ_j σ_j ∫_{S_j} G dS,  ∂φ/∂n(x_i) = σ_i/2 − (1/4π) Σ_j σ_j n_i·∇_x ∫_{S_j} G dS
// (the 'indirect' method of NEMOH/Capytaine); it converges worse for forces here (the hemisphere
// is 2–3% high at 2000 panels against ≤ 1% for the identity; docs/validation.md §6).
// G is the deep-water free-surface Green function (hydro/green_function.h), or with `depth_m`
// the finite-depth one (hydro/green_function_depth.h; "Finite depth" below). The Rankine parts
// 1/r and 1/r₁ (image above the free surface) are integrated over each triangle analytically
// (Newman 1986, "Distributions of sources and normal dipoles over a quadrilateral panel", J. Eng.
// Math. 20:113: edge logarithms and the solid angle, the latter by van Oosterom & Strackee 1983),
// so their source and dipole integrals are exact; the wave part by the centroid rule, or a
// 9-point rule (3×3 sub-triangles) for pairs closer than 3 panel sizes. Dense complex LU (LAPACK
// zgetrf/zgetrs through LAPACKE on OpenBLAS, one thread), one factorisation per frequency (per
// symmetry character) for all modes and headings.
//
// Outputs (time dependence e^{iωt}, hydro/database.h): for the radiation potentials φ_j with
// ∂φ_j/∂n = n_j (generalised normal (n, (x − G) × n)),
//   A_kj − (i/ω) B_kj = −ρ ∫_S φ_j n_k dS,
// A(∞) (G = 1/r − 1/r₁, φ = 0 on z = 0) and A(0) (G = 1/r + 1/r₁, rigid lid) from the same
// panels; for the incident wave φ_I = (i g/ω) e^{Kz − iK(x cos β + y sin β)} (unit amplitude,
// phase at G) the Froude–Krylov force X_FK = −ρ g ∫ e^{Kz − iK(…)} n dS and the scattered force
// X_sc = iωρ ∫ φ_S n dS with ∂φ_S/∂n = −∂φ_I/∂n. Consistency (PanelResult): the Haskind
// excitation iωρ ∫ (φ_I n_k − φ_k ∂φ_I/∂n) dS and the damping from the far-field radiated
// power B_jj = (ρωK/4π) ∫₀^{2π} |H_j(θ)|² dθ, H_j(θ) = ∫ (∂φ_j/∂n E − φ_j ∂E/∂n) dS with
// E = e^{Kζ + iK(ξ cos θ + η sin θ)} (source form: H_j = ∫ σ_j E dS).
//
// Irregular frequencies (option `lid`, default on): without it the equation above is singular
// at the eigenfrequencies of the interior Dirichlet problem (the body's inside, with the free-
// surface condition on its waterplane S_i), where the database is spurious (the box barge's
// B55 < 0 near 2.37 rad/s). The lid solves the extended equations of Lee, Newman & Zhu (1996),
// "An extended boundary integral equation method for the removal of irregular frequency effects",
// Int. J. Numer. Meth. Fluids 23:637 (after Kleinman 1982), with an auxiliary potential φ' on S_i
// (flat triangles at z = 0, normal +z) and no flux through it:
//   x ∈ S_b:   2π φ(x) − ∫_{S_b} φ ∂G/∂n_ξ dS − ∫_{S_i} φ' ∂G/∂n_ξ dS = −∫_{S_b} ∂φ/∂n G dS,
//   x ∈ S_i:  −4π φ'(x) − ∫_{S_b} φ ∂G/∂n_ξ dS − ∫_{S_i} φ' ∂G/∂n_ξ dS = −∫_{S_b} ∂φ/∂n G dS,
// where on S_i ∂G/∂n_ξ = ∂G/∂ζ = K G. The exact solution has φ' = 0 (the left side of the second
// is Green's identity at a point outside the fluid), and the homogeneous system has only the
// trivial solution: W = ∫_{S_b} φ ∂G/∂n + K ∫_{S_i} φ' G vanishes on S_b from inside, and the
// source layer's jump with the second equation gives ∂W/∂z = 0 on S_i, an interior mixed
// problem without eigenvalues (docs/physics.md, "Irregular frequencies").
//
// Symmetry (option `symmetry`): when the wetted panels (and the lid's) pair up under the mirror
// y → −y (port/starboard) and/or x → −x (fore/aft) about the planes through the middle of their
// extent, every influence coefficient satisfies K(g i, g j) = K(i, j) (G depends on the
// horizontal distance and z + ζ only), so the system splits by the characters χ of the
// reflection group {e, g} or {e, g_y, g_x, g_x g_y} into 2 or 4 independent systems on one
// representative panel per orbit:  Σ_b [Σ_g χ(g) K(r_a, g r_b)] x_χ(b) = (1/|G|) Σ_g χ(g) f(g r_a),
// φ(g r_a) = Σ_χ χ(g) x_χ(a) — the full-mesh potentials, the same as without (to round-off).
// Each right side (any mode, any heading) is split, so nothing assumes a mode's parity.
//
// Finite depth (option `depth_m` = h > 0; the seabed z = −h, the wetted mesh above it, no panels
// needed on the seabed): G = 1/r + 1/r₁ + 1/r₂ + G_w with r₂ the distance to the source's image
// in the seabed (ξ, η, −2h − ζ), integrated over each panel analytically like 1/r₁ (the image
// panel mirrored about z = −h), and G_w, smooth, from hydro/green_function_depth.h (a function
// of R, z and ζ separately: ∂G/∂n_ξ = −(n_x ∂_x + n_y ∂_y) G_w + n_z ∂_ζ G_w). The incident wave
// φ_I = (i g/ω) cosh k₀(z+h)/cosh k₀h e^{−i k₀(x cos β + y sin β)}, k₀ tanh k₀h = ω²/g; the
// Kochin function takes E = cosh k₀(ζ+h)/cosh k₀h e^{i k₀(…)} and the radiated power the
// finite-depth far field (B_jj = (ρω/2π) c² I_Z ∫|H_j|² dθ, panel_method.cpp); A(∞) has the
// images of φ = 0 on z = 0 and of the seabed (G∞, the same file); A(0) ("A(0) in finite depth")
// takes the channel's static function G₀ (rigid lid and seabed, the same file at K = 0), and
// exists only for the pairs of modes of which one has no net flux Q_j = ∫ n_j dS through the
// body (surge, sway, yaw; roll and pitch when the waterplane's centroid is under G): a net flux
// has nowhere to go but out, G₀ grows like −(2/h) ln R, and A_kj(0) with Q_k Q_j ≠ 0 grows like
// ln(1/ω) (heave) — those entries are listed as undefined in the database
// (SpeedData::added_mass_zero_undefined), never given a number; the mean drift in finite depth with
// the finite-depth Kochin function and momentum flux (hydro/mean_drift.h). Symmetry and the lid
// work as in deep water (G is still even under the reflections, and symmetric in z and ζ).
//
// Limits: zero speed; a flat seabed; the lid needs the
// potential formulation and star-shaped waterplanes. docs/physics.md, "Panel method".
#include <Eigen/Core>
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "buoyancy/hull.h"
#include "buoyancy/mesh.h"
#include "hydro/database.h"
#include "hydro/mean_drift.h"

namespace seaway::hydro {

/// Mirror symmetry of the wetted mesh used to reduce the system (see the file comment).
enum class PanelSymmetry {
  kAuto,           ///< every mirror plane (x and/or y) the wetted and lid panels have
  kNone,           ///< the full system
  kPortStarboard,  ///< y → −y; an error when the panels do not pair up
  kForeAft,        ///< x → −x; an error when the panels do not pair up
  kBoth,           ///< both planes (a quarter of the unknowns); an error when they do not pair
};

struct PanelMethodOptions {
  std::vector<double> omegas_rad_s;  ///< frequencies ω, ascending, > 0 (required)
  std::vector<double> headings_rad;  ///< β (hydro/database.h); default: π (head seas)
  double density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.81;
  /// Pairs closer than this many source-panel sizes get the 9-point wave-part rule.
  double near_factor = 3.0;
  /// Wetted triangles longer than this are split into 4 (repeatedly) [m]; 0: as clipped.
  double max_panel_m = 0.0;
  /// true: Green's second identity for the potential (unknowns φ_j at the centroids);
  /// false: the source distribution (unknowns σ_j). See the file comment.
  bool potential_formulation = true;
  /// Irregular-frequency removal (potential formulation only): the interior free surface is
  /// meshed from the waterline (hydro/interior_lid.h) and the extended integral equations of
  /// Lee, Newman & Zhu (1996) are solved (see the file comment).
  bool lid = true;
  double lid_panel_m = 0.0;        ///< lid triangle size [m]; 0: twice the median wetted-panel size
  bool infinite_frequency = true;  ///< also solve A(∞)
  bool zero_frequency = true;      ///< also solve A(0)
  unsigned threads = 0;            ///< assembly threads (0: the shared pool)
  /// With a symmetric body (symmetry not kNone) the lid is meshed on the reduced waterplane
  /// and mirrored, so it pairs up too. false: solve the full system on those same panels (the
  /// reference of tests/hydro/panel_method_symmetry_test.cpp and of the benchmark's baseline).
  PanelSymmetry symmetry = PanelSymmetry::kAuto;
  bool symmetry_reduce = true;
  /// Keep the body panels and the solved potentials in PanelResult (for the mean drift,
  /// hydro/mean_drift.h); costs Nb × (6 + headings) complex numbers per frequency.
  bool keep_potentials = false;
  /// panel_method(hull, …): also the mean drift (hydro/mean_drift.h), free and fixed, into
  /// the database (keeps the potentials while it runs); deep water or finite depth
  bool mean_drift = true;
  /// Water depth h [m]: ≤ 0 or ∞ deep water; finite: the seabed z = −h in the Green function
  /// (hydro/green_function_depth.h) and the incident wave; the wetted mesh must lie above it.
  double depth_m = 0.0;
};

/// Everything the solver computes, in world axes at equilibrium (free surface z = 0), about
/// the reference point (forces and moments about it).
struct PanelResult {
  std::size_t panels = 0;      ///< wetted body panels
  std::size_t lid_panels = 0;  ///< interior free-surface panels (0: no lid)
  /// max |φ| on the lid / max |φ| on the body over all solves (exactly 0 in the continuous
  /// problem: a measure of the discretisation's consistency)
  double lid_potential_ratio = 0.0;
  std::vector<Matrix6d> added_mass, damping;  ///< per ω
  Matrix6d added_mass_inf = Matrix6d::Zero(), added_mass_zero = Matrix6d::Zero();
  /// the net flux Q_j = ∫_S n_j dS of each mode's normal velocity [m², m³] (finite depth: A(0)_kj
  /// exists iff Q_k = 0 or Q_j = 0; file comment)
  Vector6d zero_frequency_flux = Vector6d::Zero();
  double wetted_area_m2 = 0.0;  ///< of the body panels (with zero_frequency) [m²]
  /// [heading][ω]: Froude–Krylov, scattered, and the Haskind total (check)
  std::vector<std::vector<Vector6c>> froude_krylov, scattered, haskind;
  /// per ω: B_jj from the far-field radiated power (check); off-diagonals 0
  std::vector<Matrix6d> damping_far_field;
  double assembly_s = 0.0, solve_s = 0.0;  ///< wall time of matrix assembly and LU + solves
  /// the LU factorisations [s]: wall time, summed over the characters' systems (which run
  /// concurrently, one per thread, so this can exceed their share of solve_s)
  double lu_s = 0.0;
  double post_s = 0.0;  ///< forces, Haskind and far-field checks after the solves (wall) [s]
  /// mirror planes used: "" (none), "y", "x" or "xy"; the solved systems have
  /// (panels + lid_panels) / 2^(planes) unknowns
  std::string symmetry;
  std::size_t green_evaluations = 0;  ///< wave-part Green-function evaluations, all ω
  // --- kept only when PanelMethodOptions::keep_potentials (hydro/mean_drift.h uses them) ---
  /// the body panels' vertices (world axes, counter-clockwise about the normal into the fluid)
  std::vector<std::array<Eigen::Vector3d, 3>> panel_vertices;
  /// per ω: Nb × (6 + headings) potentials at the body-panel centroids: columns 0–5 the
  /// radiation potentials φ_j (∂φ_j/∂n = n_j, unit velocity), then the scattered φ_S per
  /// heading (unit wave amplitude, phase at the reference point)
  std::vector<Eigen::MatrixXcd> body_potentials;
  Eigen::Vector3d ref_W = Eigen::Vector3d::Zero();  ///< the reference point [m]
  std::vector<double> headings_rad;                 ///< the headings solved [rad]
};

/// The solver on a mesh already placed at equilibrium in world axes (z = 0 the free surface;
/// only the part below z = 0 is used, clipped by buoyancy/clipping.h). Throws Error naming
/// `where` when nothing is wetted or the options are bad.
PanelResult solve_panel_method(const buoyancy::TriMesh& mesh_W, const Eigen::Vector3d& ref_W,
                               const PanelMethodOptions& o, const std::string& where);

/// The input of hydro/mean_drift.h from a result solved with keep_potentials (a copy).
DriftInput drift_input(const PanelResult& r, const PanelMethodOptions& o);

/// The database of a hull: its calm-water equilibrium (buoyancy::solve_equilibrium), the
/// solver about G, the results turned to body axes, the hydrostatic stiffness of the same
/// wetted panels, excitation per heading and frequency (the same ω axis).
Database panel_method(const buoyancy::Hull& hull, const PanelMethodOptions& o);

}  // namespace seaway::hydro
