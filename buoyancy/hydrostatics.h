#pragma once
// Calm-water hydrostatics of a closed hull mesh at a given draft, heel and trim, and the
// free-floating equilibrium for a given mass and centre of gravity.
//
// The mesh (hull frame H, z above the keel) is placed in the world by
//   p_W = R_x(heel) R_y(trim) p_H + (0, 0, −draft),
// so the draft is measured at the hull-frame origin (keel, amidships). heel > 0 is a right-hand
// rotation about x forward (starboard down); trim > 0 about y port (bow down). It is clipped at
// z = 0 (buoyancy/clipping.h) and every quantity follows from surface integrals over the wetted
// triangles by the divergence theorem, which are exact for a polyhedral hull because the
// closing waterplane lid lies at z = 0:
//   ∇ = ∫ z n_z dA,  ∇ x_B = ∫ x z n_z dA,  ∇ z_B = ∫ ½ z² n_z dA,
//   A_wp = −∫ n_z dA,  ∫_wp f(x, y) dA = −∫ f n_z dA  (f = x, y, x², y², xy).
// The quadratic integrands are integrated exactly by the 3-point edge-midpoint rule.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "buoyancy/mesh.h"

namespace seaway::buoyancy {

/// Floating position of a hull in calm water.
struct FloatingAttitude {
  double draft_m = 0.0;   ///< depth of the hull-frame origin (keel amidships) below z = 0 [m]
  double heel_rad = 0.0;  ///< rotation about x forward, > 0 starboard down [rad]
  double trim_rad = 0.0;  ///< rotation about y port, > 0 bow down [rad]
};

/// World pose of the hull frame for an attitude: p_W = R p_H + t.
Eigen::Isometry3d attitude_pose(const FloatingAttitude& a);

/// Hydrostatic table. Positions in the hull frame are suffixed _H; waterplane quantities are
/// in world axes (x, y horizontal, aligned with the hull at zero heel and trim).
struct Hydrostatics {
  FloatingAttitude attitude;
  double rho_kg_m3 = 0.0, g_m_s2 = 0.0;
  double volume_m3 = 0.0;                          ///< displaced volume ∇ [m³]
  double displacement_kg = 0.0;                    ///< ρ ∇ [kg]
  Eigen::Vector3d cb_H = Eigen::Vector3d::Zero();  ///< centre of buoyancy, hull frame [m]
  double wetted_area_m2 = 0.0;                     ///< [m²]
  double waterplane_area_m2 = 0.0;                 ///< A_wp [m²]
  Eigen::Vector3d cf_H =
      Eigen::Vector3d::Zero();  ///< centre of flotation (waterplane centroid), hull frame [m]
  double i_t_m4 =
      0.0;  ///< transverse second moment of the waterplane about its centroid, ∫(y−y_F)² dA [m⁴]
  double i_l_m4 = 0.0;  ///< longitudinal second moment, ∫(x−x_F)² dA [m⁴]
  double kb_m = 0.0;    ///< height of B above the keel (cb_H.z) [m]
  double bm_t_m = 0.0;  ///< I_T / ∇ [m]
  double bm_l_m = 0.0;  ///< I_L / ∇ [m]
  double kg_m = 0.0;    ///< height of G above the keel [m]
  double gm_t_m = 0.0;  ///< C44 / (ρ g ∇); = KB + BM_T − KG when upright [m]
  double gm_l_m = 0.0;  ///< C55 / (ρ g ∇) [m]
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  ///< buoyancy force (0, 0, ρ g ∇) [N]
  Eigen::Vector3d moment_G_W =
      Eigen::Vector3d::Zero();  ///< moment of buoyancy and weight about G [N m]
  /// Hydrostatic stiffness about G in world axes (surge, sway, heave, roll, pitch, yaw) [N/m,
  /// N/rad, N m/m, N m/rad], WAMIT User Manual (v7) eq. 3.3 with the origin at G:
  ///   C33 = ρgA_wp, C34 = ρg∫y dA, C35 = −ρg∫x dA, C44 = ρg∫y² dA + ρg∇ z_b,
  ///   C45 = −ρg∫xy dA, C46 = −ρg∇ x_b, C55 = ρg∫x² dA + ρg∇ z_b, C56 = −ρg∇ y_b,
  ///   C43 = C34, C53 = C35, C54 = C45 (x, y, z relative to G; weight m g at G).
  /// Valid for small motions about the attitude; the weight terms assume m g acts at G.
  Eigen::Matrix<double, 6, 6> stiffness = Eigen::Matrix<double, 6, 6>::Zero();
};

/// Table at a given attitude. mass_kg and cg_H (hull frame) enter the moment and GM.
Hydrostatics compute_hydrostatics(const TriMesh& mesh_H, const FloatingAttitude& att,
                                  double rho_kg_m3, double g_m_s2, double mass_kg,
                                  const Eigen::Vector3d& cg_H);

/// Displaced volume only (fast path for draft searches).
double displaced_volume(const TriMesh& mesh_H, const FloatingAttitude& att);

struct EquilibriumOptions {
  bool free_heel = true;     ///< solve heel (else keep attitude0.heel_rad)
  bool free_trim = true;     ///< solve trim (else keep attitude0.trim_rad)
  double tolerance = 1e-10;  ///< on ΔV/V and on the horizontal lever BG / L
  int max_iterations = 60;
};

struct Equilibrium {
  Hydrostatics hydrostatics;
  int iterations = 0;
  double residual = 0.0;  ///< largest scaled residual at the end
};

/// Finds draft (and heel, trim if free) so that ρ g ∇ = m g and B lies vertically above G.
/// Throws seaway::Error when the hull cannot carry the mass (it would sink) or Newton fails.
Equilibrium solve_equilibrium(const TriMesh& mesh_H, double mass_kg, const Eigen::Vector3d& cg_H,
                              double rho_kg_m3, double g_m_s2, const EquilibriumOptions& opts = {},
                              const FloatingAttitude& attitude0 = {});

}  // namespace seaway::buoyancy
