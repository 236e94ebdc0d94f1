#pragma once
// A hull: its physics mesh, mass properties and hydrodynamic coefficients (the model; it is
// immutable after load). Read from a hull JSON file (docs/hulls.md documents every key, unit
// and default); bundled hulls live in assets/hulls/<name>.json.
//
// Frames: the mesh and every position in the file are in the hull frame H (x forward, y port,
// z up, origin on the keel amidships: z is height above the keel). The body frame B has the
// same axes with its origin at the centre of gravity: r_B = r_H − cg_H.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "buoyancy/mesh.h"

namespace seaway::buoyancy {

/// Per-panel drag coefficients (docs/hulls.md, "Damping").
struct PanelDragCoefficients {
  double linear_pressure_pa_s_m = 0.0;  ///< C_L: linear pressure drag [Pa per m/s] (= N s/m³)
  double cd_pressure = 0.5;   ///< quadratic drag coefficient, panel moving into the water [-]
  double cd_suction = 0.25;   ///< quadratic coefficient, panel moving away (suction side) [-]
  bool skin_friction = true;  ///< ITTC-57 friction on the tangential relative velocity
  double form_factor = 0.0;   ///< (1 + k) − 1: friction multiplier minus one [-]
  double kinematic_viscosity_m2_s = 1.19e-6;  ///< ν [m²/s] (sea water at 15 °C, ITTC 2011)
};

/// The settings of `"hydrodynamics": {"strip_theory": {...}}` (docs/hulls.md, "Strip theory"):
/// what hydro::strip_theory computes for the hull. Unset values take defaults chosen from the
/// hull's size by config/hydrodb/loader.h.
struct StripTheorySettings {
  int stations = 40;  ///< equal strips along the waterline
  int panels = 20;    ///< panels on each half section
  /// Froude numbers Fn = U/√(g L_wl); empty: 0, 0.1, 0.2, 0.3 (unless speeds_m_s is given)
  std::vector<double> froude_numbers;
  std::vector<double> speeds_m_s;    ///< forward speeds [m/s] instead of froude_numbers
  std::vector<double> headings_deg;  ///< β [deg] in [0, 180], ascending; empty: 0 to 180 by 15
  /// Wave-frequency range [rad/s]; unset: λ/L 0.25 to 6 (and the natural periods)
  std::optional<std::pair<double, double>> omega_range_rad_s;
  int frequencies = 40;  ///< points on each frequency axis
  /// Wave frequencies [rad/s] used exactly as given (ascending, > 0); when set they replace
  /// omega_range_rad_s and frequencies for the excitation axis (the radiation axis spans the
  /// encounter frequencies they reach, with as many points).
  std::vector<double> wave_omegas_rad_s;
  bool viscous_roll_damping = true;
  double roll_amplitude_deg = 5.73;  ///< amplitude for Ikeda's equivalent linear damping
};

/// The settings of `"hydrodynamics": {"panel_method": {...}}` (docs/hulls.md, "Panel method"):
/// what hydro::panel_method computes for the hull (zero speed, deep or finite depth).
struct PanelMethodSettings {
  /// Wetted triangles longer than this are split (4-way, repeatedly) [m]; 0: the mesh as is.
  double max_panel_m = 0.0;
  std::vector<double> headings_deg;  ///< β [deg] in [0, 180], ascending; empty: 0 to 180 by 15
  /// Wave-frequency range [rad/s]; unset: λ/L 0.25 to 6 (and the natural periods)
  std::optional<std::pair<double, double>> omega_range_rad_s;
  int frequencies = 20;      ///< points on the frequency axis
  bool lid = true;           ///< irregular-frequency removal by an interior free-surface lid
  double lid_panel_m = 0.0;  ///< lid triangle size [m]; 0: twice the median wetted-panel size
  /// mirror symmetry used to reduce the system: "auto", "none", "port_starboard", "fore_aft"
  /// or "both" (hydro::PanelSymmetry)
  std::string symmetry = "auto";
  /// water depth [m]: ≤ 0 (or absent) deep water; > 0 a seabed at z = −depth_m (the mean drift
  /// is then not computed: deep water only)
  double depth_m = 0.0;
};

/// The settings of `"hydrodynamics": {"drift_force": {...}}` (docs/formats.md, "Drift force"):
/// the opt-in time-domain mean and slowly varying wave drift force from the database's drift
/// coefficients (engine/drift_element.h; docs/physics.md, "Drift force in the time domain").
struct DriftForceSettings {
  bool enabled = false;  ///< the key is present
  /// which of the database's tables: the body floating freely (false) or held fixed (true);
  /// body "auto" (the default) is free, and fixed for a scenario vessel held "fixed"
  bool fixed_body = false;
  bool body_auto = true;  ///< "body" not given ("auto")
  /// true: the whole drift coefficient; false (default): only the part the nonlinear
  /// Froude–Krylov and hydrostatic pressure on the instantaneous surface does not contain
  bool full = false;
};

/// The hull file's "hydrodynamics" key: where its hydrodynamic database comes from
/// (docs/formats.md). Resolved into a hydro::Database by config/hydrodb/loader.h.
struct HydrodynamicsSpec {
  enum class Kind { kNone, kWamit, kCapytaine, kBemio, kStripTheory, kPanelMethod };
  Kind kind = Kind::kNone;  ///< kNone: the constant added_mass/damping estimates
  std::string file;         ///< absolute path of the .1 / .nc / .h5 file
  double ulen_m = 1.0;      ///< WAMIT ULEN [m]
  /// WAMIT files' conventions (config/hydrodb/wamit.h WamitConventions): x aft, y starboard
  /// (z up always), .1 with I the radiating mode, β the direction the waves come from.
  bool wamit_x_aft = false, wamit_y_starboard = false, wamit_i_radiating = false,
       wamit_heading_from = false;
  /// The point the data refer to, hull frame [m] (WAMIT origin, Capytaine rotation centre);
  /// unset: on the design waterline (float_at_draft_m) above G, or G itself without a draft.
  std::optional<Eigen::Vector3d> reference_point_H;
  int body = 1;                      ///< BEMIO body number (/bodyN)
  std::string strip_theory_json;     ///< the strip_theory object, as JSON text (settings)
  StripTheorySettings strip_theory;  ///< the same, parsed
  std::string panel_method_json;     ///< the panel_method object, as JSON text (settings)
  PanelMethodSettings panel_method;  ///< the same, parsed
  DriftForceSettings drift_force;    ///< "drift_force": the time-domain drift element
};

/// The MMG standard method's coefficients of a hull (Yasukawa & Yoshimura 2015, J Mar Sci
/// Technol 20:37–52; docs/physics.md, "MMG standard method"), as the paper gives them: primes
/// (forces / ½ρ L d U², moments / ½ρ L² d U², lengths / L) in the paper's axes (x forward,
/// y starboard, z down) about midship. The hull file's "manoeuvring": {"mmg": {...}}
/// (docs/hulls.md); engine/mmg.h makes the dimensional forces in seaway's axes. Midship is
/// x = 0 of the hull frame; x_G is the hull's cg_H.x().
struct MmgCoefficients {
  double L_m = 0.0;  ///< L_pp [m] (the length of the primes)
  double d_m = 0.0;  ///< draught d of the primes [m]
  // hull forces (paper eq. 8–10)
  double R_0 = 0.0, X_vv = 0.0, X_vr = 0.0, X_rr = 0.0, X_vvvv = 0.0;
  double Y_v = 0.0, Y_r = 0.0, Y_vvv = 0.0, Y_vvr = 0.0, Y_vrr = 0.0, Y_rrr = 0.0;
  double N_v = 0.0, N_r = 0.0, N_vvv = 0.0, N_vvr = 0.0, N_vrr = 0.0, N_rrr = 0.0;
  // propeller (eq. 12–17): K_T = k_0 + k_1 J + k_2 J²; the wake in manoeuvring motion either
  //   1 − w_P = (1 − w_P0)[1 + (1 − e^{−C_1|β_P|})(C_2 − 1)]  (wake_c1c2: the paper's eq. 16), or
  //   w_P = w_P0 exp(−4 β_P²)  (the form of the public ports the reference CSV was checked on)
  double D_P_m = 0.0;                       ///< propeller diameter [m]
  double t_P = 0.0, w_P0 = 0.0, x_P = 0.0;  ///< thrust deduction, wake at β = 0, x_P' (−)
  double k_0 = 0.0, k_1 = 0.0, k_2 = 0.0;
  bool wake_c1c2 = false;  ///< the C_1, C_2 wake model (given in the file) instead of exp(−4β_P²)
  double C_1 = 0.0, C_2_plus = 0.0,
         C_2_minus = 0.0;  ///< wake change with β_P (C_2 for β_P > 0 / ≤ 0)
  // rudder (eq. 18–26)
  double A_R_m2 = 0.0, H_R_m = 0.0;                             ///< rudder area [m²], span [m]
  double t_R = 0.0, a_H = 0.0, x_H = 0.0, x_R = 0.0;            ///< x_H', x_R' (−)
  double epsilon = 0.0, kappa = 0.0, f_alpha = 0.0, l_R = 0.0;  ///< l_R' (−)
  double gamma_R_plus = 0.0, gamma_R_minus = 0.0;  ///< flow straightening for β_R > 0 / ≤ 0
  // added masses (primes; m_x, m_y / ½ρ L² d, J_z / ½ρ L⁴ d) — the hull file's added_mass
  // is set from them when it gives none (docs/hulls.md)
  double m_x = 0.0, m_y = 0.0, J_z = 0.0;
};

/// The windage of a hull above the water, as Isherwood's (1973) wind-load regression needs it
/// (engine/wind_load.h; docs/physics.md, "Wind"). The hull file's "windage": {...}
/// (docs/hulls.md, "Windage"). Lengths and areas at the hull's own scale.
struct Windage {
  double length_m = 0.0;                ///< L: length overall [m]
  double beam_m = 0.0;                  ///< B [m]
  double frontal_area_m2 = 0.0;         ///< A_T: transverse (frontal) projected area [m²]
  double lateral_area_m2 = 0.0;         ///< A_L: lateral projected area [m²]
  double superstructure_area_m2 = 0.0;  ///< A_SS: lateral area of the superstructure [m²]
  double perimeter_m =
      0.0;  ///< S: perimeter of the lateral projection, less the waterline and masts [m]
  double centroid_from_bow_m = 0.0;  ///< C: distance of A_L's centroid from the bow [m]
  int mast_groups = 0;               ///< M: distinct groups of masts or king posts [-]
  double bow_x_m = 0.0;              ///< hull-frame x of the bow (forward end of L) [m]
  /// hull-frame z of A_L's centroid [m]: the sway force acts there (a heel moment about G)
  double centroid_z_m = 0.0;
};

struct Hull {
  std::string name;    ///< bundled name or file stem
  std::string source;  ///< the file it came from (for messages)
  std::string description;
  TriMesh mesh_H;                ///< physics mesh, hull frame [m], closed and outward
  std::string mesh_file;         ///< the mesh file when not generated ("" for generators)
  std::string generator;         ///< generator name or ""
  std::string visual_mesh_file;  ///< optional mesh for looks only (absolute path or "")

  double water_density_kg_m3 = 1025.0;  ///< design water (hydrostatics table, float_at_draft)
  double mass_kg = 0.0;                 ///< m [kg]
  Eigen::Vector3d cg_H = Eigen::Vector3d::Zero();  ///< centre of gravity, hull frame [m]
  Eigen::Vector3d gyradius_m =
      Eigen::Vector3d::Zero();  ///< radii of gyration kxx, kyy, kzz about G [m]
  Eigen::Matrix<double, 6, 6> added_mass =
      Eigen::Matrix<double, 6, 6>::Zero();  ///< A [kg, kg m, kg m²], body axes at G
  Eigen::Matrix<double, 6, 6> linear_damping =
      Eigen::Matrix<double, 6, 6>::Zero();  ///< B1 [N s/m, N m s/rad…]
  /// B_m: linear manoeuvring damping [N s/m, N s, N m s] — the TOTAL steady derivatives of a
  /// ship in surge, sway and yaw (rows and columns 0, 1, 5 only; e.g. −Y_v, −Y_r, −N_v, −N_r),
  /// "damping": {"manoeuvring": …}. Without a hydrodynamic database it acts like B1; with one it
  /// is kept beside the radiation, less the radiation's own steady part
  /// (hydro::manoeuvring_residual), where B1 is dropped.
  Eigen::Matrix<double, 6, 6> manoeuvring_damping = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> quadratic_damping =
      Eigen::Matrix<double, 6, 1>::Zero();  ///< B2 diag [N s²/m², N m s²/rad²]
  PanelDragCoefficients drag;
  /// "manoeuvring": {"mmg": …}: the MMG model owns surge, sway and yaw (engine/mmg.h); unset: none.
  std::optional<MmgCoefficients> mmg;
  /// "windage": {...}: the above-water areas for the wind load (engine/wind_load.h); unset: none.
  std::optional<Windage> windage;
  std::optional<double> design_draft_m;  ///< float_at_draft_m when given [m]
  HydrodynamicsSpec hydrodynamics;       ///< "hydrodynamics": its database, if any
  /// "dis_entity_type": [country, category, subcategory, specific] of the DIS entity type after
  /// kind 1 (platform) and domain 3 (surface) (SISO-REF-010); empty when not given (the
  /// --dis-type flag then applies; docs/interop.md).
  std::vector<int> dis_entity_type;
  std::vector<std::string> warnings;  ///< from mesh validation and loading

  /// The mesh in the body frame (origin at G).
  TriMesh mesh_B() const;
  /// 6×6 rigid-body mass matrix at G, body axes (diag m, m, m, m kxx², m kyy², m kzz²).
  Eigen::Matrix<double, 6, 6> mass_matrix() const;
  /// Length, breadth and depth of the mesh bounding box [m].
  Eigen::Vector3d extent_m() const;
};

/// Directory of the bundled assets: $SEAWAY_ASSETS when set, else the source tree's assets/
/// (compile-time SEAWAY_ASSET_DIR).
std::filesystem::path asset_dir();

/// The bundled hull names (assets/hulls/*.json stems), sorted.
std::vector<std::string> bundled_hulls();

}  // namespace seaway::buoyancy
