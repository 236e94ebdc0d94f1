#pragma once
// A hull's hydrodynamic database: the frequency-domain radiation and excitation coefficients
// that the Cummins time-domain forces (engine) and the linear frequency-domain model use.
// Filled by an importer (config/hydrodb: WAMIT, Capytaine NetCDF, BEMIO HDF5) or by seaway's
// strip theory (hydro/strip_theory.h). Plain data: no file format appears here.
//
// Conventions (docs/physics.md, "Hydrodynamic database"):
// - SI, dimensional (kg, kg m, kg m², N s/m, …): the importers remove ρ, g, ULEN scalings.
// - Body axes B (x forward, y port, z up), every 6×6 and 6-vector about G (the hull's centre of
//   gravity); importers whose data refer to another point transform to G before filling this.
// - Mode order surge, sway, heave, roll, pitch, yaw (index 0…5).
// - Heading β = the project's encounter angle μ: the angle from the direction the waves travel
//   to the hull's x axis; β = 0 following seas, π head seas, π/2 waves travelling to port
//   (from starboard). Same as WAMIT's β.
// - Time dependence e^{iωt}: a quantity Q(t) = Re{Q̂ e^{iω_e t}}; the phase of Q̂ is a lead over
//   the incident wave elevation at G's mean position (WAMIT's convention, moved from the origin
//   to G). Capytaine's e^{−iωt} data are conjugated on import.
// - Frequencies: radiation coefficients A, B are tabulated against the frequency of oscillation,
//   which is the encounter frequency ω_e. Excitation is tabulated against the absolute wave
//   frequency ω (deep or finite depth as `depth_m` says) and heading β, and gives the complex
//   force amplitude per unit wave amplitude acting at ω_e = ω − k U cos β. At U = 0 the two
//   frequency axes coincide.
// - Excitation is split: F_exc = F_FK + F_sc. The time domain adds only F_sc (the nonlinear
//   Froude–Krylov and hydrostatic panel pressure is already there); the linear model uses both.
#include <Eigen/Core>
#include <array>
#include <complex>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "core/frames.h"

namespace seaway::hydro {

/// Where the coefficients came from; every output that uses a database names it.
enum class Method {
  kConstantEstimate,  ///< no database: the hull file's constant A and B (estimates)
  kImported,          ///< read from a BEM code's files (WAMIT, Capytaine, BEMIO)
  kStripTheory,       ///< computed by seaway's strip theory
  kAnalytic,          ///< built from published exact data (e.g. Hulme's hemisphere)
  kPanelMethod,       ///< computed by seaway's 3D panel method (hydro/panel_method.h)
};

/// One forward speed's coefficients.
struct SpeedData {
  double speed_m_s = 0.0;  ///< U [m/s], along body +x
  /// A(ω_e), B(ω_e) at each of Database::omegas_rad_s [kg…, N s/m…]; radiation only.
  std::vector<Matrix6d> added_mass;
  std::vector<Matrix6d> damping;
  Matrix6d added_mass_inf = Matrix6d::Zero();  ///< A(∞) [kg…]
  Matrix6d damping_inf = Matrix6d::Zero();     ///< B(∞) (≠ 0 at forward speed in strip theory)
  bool has_added_mass_zero = false;
  Matrix6d added_mass_zero = Matrix6d::Zero();  ///< A(0) when the source gives it
  /// A(0) entries (row, column; 0-based) that do not exist: in finite depth the zero-frequency
  /// limit of a pair of modes that both move fluid through the waterplane (heave; roll and pitch
  /// when the waterplane's centroid is off G) grows like ln(1/ω) (hydro/panel_method.h,
  /// "A(0) in finite depth"). Their added_mass_zero entries are 0 and mean nothing: the
  /// low-frequency interpolation holds A(ω₀) there, the WAMIT export writes no A(0), a move of
  /// the reference point drops A(0).
  std::vector<std::array<int, 2>> added_mass_zero_undefined;
  /// Equivalent linear viscous damping (e.g. Ikeda roll damping) at each ω_e, NOT radiation:
  /// never part of the retardation kernel. Empty when the source has none.
  std::vector<Matrix6d> viscous_damping;
  /// Excitation per unit wave amplitude [N/m, N m/m], indexed [heading][wave frequency]
  /// (Database::headings_rad × Database::excitation_omegas_rad_s). Empty when absent.
  std::vector<std::vector<Vector6c>> froude_krylov;
  std::vector<std::vector<Vector6c>> scattered;
  /// Mean (second-order) drift force per unit wave amplitude squared [N/m², N m/m²], body
  /// axes about G, [heading][wave frequency] like the excitation; regular waves, the body
  /// freely floating (what the time domain would use). Far field (momentum conservation:
  /// surge, sway, yaw; heave, roll, pitch 0) and near field (pressure integration, six).
  /// Empty when absent (hydro/mean_drift.h; WAMIT .8 and .9).
  std::vector<std::vector<Vector6d>> drift_far_field, drift_near_field;
  /// the same with the body held fixed (diffraction only)
  std::vector<std::vector<Vector6d>> drift_far_field_fixed, drift_near_field_fixed;
};

struct Database {
  Method method = Method::kConstantEstimate;
  std::string label;   ///< in words, for tables and legends: "WAMIT import (hemisphere.1)", …
  std::string source;  ///< the file(s) or settings it came from (for messages)
  double density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.81;
  double depth_m = std::numeric_limits<double>::infinity();  ///< water depth [m]; ∞ = deep
  /// Radiation frequency axis (ω_e), ascending, > 0 [rad/s].
  std::vector<double> omegas_rad_s;
  /// Excitation frequency axis (absolute wave frequency ω), ascending, > 0 [rad/s].
  std::vector<double> excitation_omegas_rad_s;
  /// Headings β, ascending in [0, 2π) [rad] (see conventions above).
  std::vector<double> headings_rad;
  /// Per forward speed, ascending in speed_m_s.
  std::vector<SpeedData> speeds;
  /// Linear hydrostatic stiffness about G [N/m, N, N m/rad] when the source gives it.
  bool has_hydrostatic_stiffness = false;
  Matrix6d hydrostatic_stiffness = Matrix6d::Zero();
  /// Notes from the source worth showing the user (e.g. "excitation not split: no .3fk").
  std::vector<std::string> warnings;
};

}  // namespace seaway::hydro

// --- operations on a database (hydro/database.cpp) ------------------------------------------
namespace seaway::hydro {

/// Throws seaway::Error("<where>: <field>: <problem>") unless the database is consistent:
/// non-empty ascending positive frequency axes, headings ascending in [0, 2π), speeds
/// ascending, every per-speed table of the right size, every number finite.
void validate(const Database& db, const std::string& where);

/// How interpolation treats frequencies outside the data's range.
struct InterpolationOptions {
  /// false: a frequency outside [ω_min, ω_max] throws an Error naming the range. true: the
  /// documented tail — above ω_max, A → A(∞) as (A(ω_max) − A∞)(ω_max/ω)² and
  /// B − B∞ ∝ ω⁻ⁿ (n fitted per coupling to the last two points, clamped to [1, 8]; 3 when
  /// the fit is undefined); below ω_min, A is held (or interpolated to A(0) when given) and
  /// B − B∞ ∝ ω^p to 0 at ω = 0 (p from the first two points, clamped to [1, 6]); excitation is
  /// held at the end value below ω_min and decays as (ω_max/ω)² above.
  bool frequency_tail = false;
  /// false: a speed outside the data's speeds throws; true: the nearest speed is used.
  bool hold_speed = false;
};

/// Radiation coefficients at one encounter frequency and speed.
struct Radiation {
  Matrix6d added_mass = Matrix6d::Zero();       ///< A(ω_e)
  Matrix6d damping = Matrix6d::Zero();          ///< B(ω_e), radiation
  Matrix6d viscous_damping = Matrix6d::Zero();  ///< equivalent linear viscous damping
};

/// The database's equivalent linear viscous damping (e.g. Ikeda's roll damping) as ONE
/// constant matrix, the value at the undamped roll natural frequency ω₄ = √(C44 / (M44 +
/// A44(ω₄))) (fixed point from A(∞), M the rigid-body mass matrix about G, C44 the database's
/// hydrostatic stiffness), at speed U (nearest speed outside the data; ω₄ held inside the
/// frequency range). An equivalent linearisation is made at one amplitude and frequency; the roll
/// resonance is where the damping matters, so both the time domain (engine/hydro_forces.h) and
/// the linear model (hydro/linear_model.h) apply this same value at every frequency. Zero when
/// the database has no viscous damping, no hydrostatic stiffness or C44 ≤ 0.
Matrix6d equivalent_viscous_damping(const Database& db, double speed_m_s, const Matrix6d& mass);

/// A(ω_e), B(ω_e) by linear interpolation in ω_e and speed U.
Radiation radiation_at(const Database& db, double omega_e_rad_s, double speed_m_s,
                       const InterpolationOptions& opts = {});
/// A(∞) and B(∞) at speed U (linear in U).
Matrix6d added_mass_inf_at(const Database& db, double speed_m_s,
                           const InterpolationOptions& opts = {});
Matrix6d damping_inf_at(const Database& db, double speed_m_s,
                        const InterpolationOptions& opts = {});

/// Which part of the excitation.
enum class Excitation { kFroudeKrylov, kScattered, kTotal };

/// Excitation per unit amplitude at absolute wave frequency ω, heading β, speed U: linear in
/// ω and U, linear in β on the data's headings, periodic over 2π; when every heading lies in
/// [0, π] the hull is taken as port–starboard symmetric: X(2π − β) = S X(β), S flips the sign
/// of sway, roll and yaw. Throws when the database has no such excitation.
Vector6c excitation_at(const Database& db, Excitation part, double omega_rad_s, double beta_rad,
                       double speed_m_s, const InterpolationOptions& opts = {});

/// Bracket of x in an ascending axis: index i and weight w so that value = (1−w) v[i] + w v[i+1]
/// (i + 1 clamped for a one-point axis). Caller checks the range.
struct Bracket {
  std::size_t i = 0;
  double w = 0.0;
};
Bracket bracket(const std::vector<double>& axis, double x);

/// The generalised-velocity transform from G to a point P at d_BP = p_P − p_G (body axes):
/// ν_P = T ν_G, T = [[I, −[d]×], [0, I]]; wrenches go back as τ_G = Tᵀ τ_P.
Matrix6d point_transform(const Eigen::Vector3d& d_GP_B);
/// M_G = Tᵀ M_P T for a 6×6 (A, B, C) given about P.
Matrix6d matrix_to_g(const Matrix6d& m_P, const Eigen::Vector3d& d_GP_B);
/// An excitation 6-vector given about P with phase relative to the wave elevation at P,
/// returned about G with phase relative to the elevation at G: τ_G = Tᵀ τ_P e^{i k (d_GP·e_β)}
/// (incident elevation ∝ e^{−i k (x cos β + y sin β)}, e^{iωt}: deep or finite depth k).
Vector6c excitation_to_g(const Vector6c& x_P, const Eigen::Vector3d& d_GP_B, double k_rad_m,
                         double beta_rad);
/// Moves a whole database from reference point P (d_GP_B = p_P − p_G, body axes) to G (the
/// mean drift tables too: their moments M_G = M_P + d × F).
void transform_to_g(Database& db, const Eigen::Vector3d& d_GP_B);

/// "constant estimates", "imported database", "strip theory", "analytic data", "panel method".
const char* method_name(Method m);

}  // namespace seaway::hydro
