#pragma once
// A soft horizontal restraint: springs and dampers on surge, sway and yaw that tie a hull to a
// carriage moving at constant speed U along a fixed heading (the towing tank's carriage, and a
// scenario vessel's `restraint`). Stiffness and damping per dof i ∈ {surge, sway, yaw}, in the
// carriage's axes (x along its heading, y to port, z up):
//   k_i = (M + A)_ii ω_r²,   c_i = 2 ζ (M + A)_ii ω_r,   ω_r = 2π / T_r,
// a natural period T_r long against the wave periods, so the restraint barely acts at the wave
// frequency (its dynamic stiffness there is (T/T_r)² of the inertia) yet holds the hull
// against drift forces. Heave, roll and pitch stay free. The same diagonal k, c enter the
// linear frequency-domain model (buoyancy/panel_linear_model.h, extra_stiffness/extra_damping), so
// both sides carry the same restraint.
#include <Eigen/Core>

#include "buoyancy/hull.h"
#include "engine/world.h"
#include "hydro/database.h"
#include "ocean/wave_field.h"

namespace seaway::sim {

/// Stiffness and damping per dof (surge, sway, heave, roll, pitch, yaw), diagonal, carriage
/// axes at G [N/m, N m/rad; N s/m, N m s/rad].
struct Restraint {
  Eigen::Matrix<double, 6, 1> stiffness = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> damping = Eigen::Matrix<double, 6, 1>::Zero();
};

/// The soft surge/sway/yaw restraint of natural period period_s [s] and damping ratio
/// damping_ratio [-] for the hull (rigid-body mass plus added mass). Throws seaway::Error on
/// period_s ≤ 0 or a negative damping ratio.
Restraint soft_restraint(const buoyancy::Hull& hull, double period_s, double damping_ratio);

/// Where the carriage is: G's position at t = 0 [m, world], its compass-free yaw (angle of
/// the carriage's x axis from world x, counter-clockwise) [rad], its speed along x [m/s], and
/// a constant force along its x axis (e.g. the calm-water resistance at U, so that the surge
/// spring carries no steady load) [N].
struct Carriage {
  Eigen::Vector3d p0_W = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  double speed_m_s = 0.0;
  double tow_force_N = 0.0;
};

/// The restraint's wrench on the hull (world axes, about G), for World::set_external_wrench:
/// with d = R_zᵀ (p_G − p0 − U t x̂_c) and the velocity relative to the carriage in its axes,
///   F_x = F_tow − k_x d_x − c_x (u − U),  F_y = −k_y d_y − c_y v,  N_z = −k_ψ Δψ − c_ψ r,
/// Δψ the yaw from the carriage's heading (wrapped to ±π).
engine::ExternalWrench restraint_wrench(const Restraint& r, const Carriage& c);

/// The calm-water force opposing steady motion at speed_m_s along the hull's x axis, for the
/// hull at pose (G in the world; panel pressure, drag and hull damping, no waves): the tow
/// force that keeps a carriage's surge spring unloaded [N]. Zero at rest.
double calm_water_tow_force(const buoyancy::Hull& hull, const Pose& pose, double speed_m_s,
                            const ocean::WaveFieldOptions& field_options);

/// The yaw stiffness a restraint adds for a hull with a hydrodynamic database at speed_m_s
/// [N m/rad] (0 without a database or at U = 0): the radiation's destabilising yaw moment at
/// speed (the Munk-like N = U (B₆₂(ω, U) − B₆₂(ω, 0)) ψ of v_B ⊃ −Uψ; for strip theory
/// U² A₂₂(ω), up to ~7× the soft yaw spring for Wigley III at Fn 0.3), which the soft spring
/// alone cannot hold: twice its largest value over the data's ω (U·B₆₂(∞, U) without zero
/// speed in the data). The towing tank (sim/towing_tank.h), a scenario's `restraint`
/// (sim/scenario_world.h) and the linear metrics (sim/metrics.cpp) add the same.
double speed_yaw_stiffness(const hydro::Database* db, double speed_m_s);

}  // namespace seaway::sim
