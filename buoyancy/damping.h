#pragma once
// Damping force terms (docs/hulls.md, "Damping"):
//  - per-panel pressure drag, linear and quadratic in the normal relative velocity with
//    separate coefficients for the pressure side (panel moving into the water) and the suction
//    side (Kerner 2015, "Water interaction model for boats in video games", Gamasutra —
//    its C_PD1/C_PD2 and C_SD1/C_SD2 terms, with the fall-off exponents set to 1 and 2);
//  - ITTC-57 skin friction on the tangential relative velocity;
//  - per-hull 6×6 linear plus diagonal quadratic damping in body axes (radiation, roll).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "buoyancy/hull.h"

namespace seaway::buoyancy {

/// ITTC-57 model–ship correlation line C_F = 0.075 / (log10 Re − 2)² (ITTC 1957). Valid for
/// turbulent flow, Re ≳ 1e5; Re is clamped to [1e5, 1e10] here.
double ittc57_friction_coefficient(double reynolds);

/// Drag force on one submerged panel of area A [m²] with outward unit normal n and velocity
/// relative to the water v_rel = v_panel − u_wave [m/s]:
///   F_p = −A [C_L v_n + ½ ρ C_D |v_n| v_n] n,  C_D = cd_pressure if v_n > 0 else cd_suction,
///   F_f = −½ ρ C_F (1 + k) A |v_t| v_t,        v_n = v_rel·n, v_t = v_rel − v_n n.
/// pressure_drag and friction receive the two parts [N]. The panel forces' stage 3 evaluates
/// the same formulas vectorised (buoyancy/piece_kernel.inc); these scalar functions are the
/// reference it is tested against (PanelForces.WholeTriangleKernelMatchesPerTriangleSums).
/// The pressure-drag part of panel_drag alone, for the normal relative velocity v_n [N].
inline Eigen::Vector3d panel_pressure_drag(const PanelDragCoefficients& c, double rho,
                                           double area_m2, const Eigen::Vector3d& n, double vn) {
  const double cd = vn > 0.0 ? c.cd_pressure : c.cd_suction;
  // F_p = −A [C_L v_n + ½ ρ C_D |v_n| v_n] n
  return -area_m2 * (c.linear_pressure_pa_s_m * vn + 0.5 * rho * cd * std::abs(vn) * vn) * n;
}

/// The skin friction alone: F_f = −½ ρ C_F (1 + k) A |v_t| v_t, v_t = v_rel − (v_rel·n) n.
inline void panel_friction(const PanelDragCoefficients& c, double rho, double cf, double area_m2,
                           const Eigen::Vector3d& n, const Eigen::Vector3d& v_rel,
                           Eigen::Vector3d& friction) {
  if (c.skin_friction && cf > 0.0) {
    const Eigen::Vector3d vt = v_rel - v_rel.dot(n) * n;
    friction = -0.5 * rho * cf * (1.0 + c.form_factor) * area_m2 * vt.norm() * vt;
  } else {
    friction.setZero();
  }
}

inline void panel_drag(const PanelDragCoefficients& c, double rho, double cf, double area_m2,
                       const Eigen::Vector3d& n, const Eigen::Vector3d& v_rel,
                       Eigen::Vector3d& pressure_drag, Eigen::Vector3d& friction) {
  pressure_drag = panel_pressure_drag(c, rho, area_m2, n, v_rel.dot(n));
  panel_friction(c, rho, cf, area_m2, n, v_rel, friction);
}

/// Hull damping wrench in body axes at G: τ = −B1 ν − diag(B2) |ν| ν, ν = (v_B, ω_B)
/// (body-frame velocity of G and angular velocity). Linear B1 stands for wave radiation and
/// roll damping (Journée & Massie 2001 ch. 6; Himeno 1981 for roll); B2 for viscous drag.
Eigen::Matrix<double, 6, 1> hull_damping(const Hull& hull, const Eigen::Matrix<double, 6, 1>& nu);

}  // namespace seaway::buoyancy
